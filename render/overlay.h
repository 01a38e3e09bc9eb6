#pragma once
// Marks drawn on the CPU over a rendered frame besides text (image.h): the force-arrow legend.
#include "render/image.h"

namespace gimbal::render {

// 1, 2 or 5 times a power of ten, the largest not above x (x > 0).
double nice_below(double x);
// "50 N", "2.5 kN", "1e+06 N".
std::string force_label(double newtons);

// A scale bar for the reaction arrows in the bottom-right corner of the panel (x, y, w, h): an
// arrow of a round force, at `px_per_newton` (true at the depth of the view's centre in a
// perspective view, everywhere in an orthographic one), with its value. Nothing when it would not fit.
void draw_force_legend(Image& image, int x, int y, int w, int h, double px_per_newton, int scale);

}  // namespace gimbal::render
