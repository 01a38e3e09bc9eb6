#include "render/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gimbal::render {

double nice_below(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  const double m = x / p;
  return p * (m >= 5 ? 5 : m >= 2 ? 2 : 1);
}

std::string force_label(double f) {
  char buf[32];
  if (f >= 1e3 && f < 1e6) std::snprintf(buf, sizeof buf, "%g kN", f / 1e3);
  else std::snprintf(buf, sizeof buf, "%g N", f);
  return buf;
}

void draw_force_legend(Image& image, int x, int y, int w, int h, double px_per_newton, int scale) {
  if (!(px_per_newton > 0) || !std::isfinite(px_per_newton)) return;
  const double force = nice_below(0.15 * w / px_per_newton);   // a bar of 6 to 15 % of the panel
  const int length = int(std::lround(force * px_per_newton));
  const std::string label = force_label(force);
  const int margin = 4 * scale, pad = 2 * scale, gap = 3 * scale, thick = std::max(2, scale + 1);
  const int box_w = length + gap + text_width(label, scale) + 2 * pad, box_h = text_height(scale) - scale + 2 * pad;
  const int bx = x + w - margin - box_w - 4 * scale, by = y + h - margin - box_h;
  if (length < 4 * scale || bx < x + margin) return;
  for (int yy = std::max(by, 0); yy < std::min(by + box_h, image.height); ++yy)
    for (int xx = std::max(bx, 0); xx < std::min(bx + box_w, image.width); ++xx) {
      uint8_t* p = image.at(xx, yy);
      for (int k = 0; k < 3; ++k) p[k] = uint8_t((p[k] * 90 + 255 * 166) / 256);
      if (image.channels == 4) p[3] = 255;
    }
  const uint8_t ink[3] = {217, 56, 31};   // the arrows' colour (draw_elements.cc kArrowColor)
  const int cy = by + box_h / 2, x0 = bx + pad, head = std::min(length / 2, 4 * thick);
  auto put = [&](int xx, int yy) {
    if (xx < 0 || yy < 0 || xx >= image.width || yy >= image.height) return;
    uint8_t* p = image.at(xx, yy);
    for (int k = 0; k < 3; ++k) p[k] = ink[k];
  };
  for (int xx = x0; xx < x0 + length - head; ++xx)
    for (int t = -thick / 2; t < thick - thick / 2; ++t) put(xx, cy + t);
  for (int k = 0; k < head; ++k)   // the head: a triangle narrowing to the tip
    for (int t = -(head - k) * 3 / 4; t <= (head - k) * 3 / 4; ++t) put(x0 + length - head + k, cy + t);
  const uint8_t text_ink[3] = {25, 25, 30};
  draw_text(image, x0 + length + gap, by + pad + scale, label, scale, text_ink);
}

}  // namespace gimbal::render
