#include "render/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "common/errors.h"
#include "common/run_format.h"

namespace gimbal::render {
namespace {
constexpr double kPi = 3.14159265358979323846;
glm::vec3 g(const Vec3& v) { return glm::vec3(float(v.x()), float(v.y()), float(v.z())); }
const Vec3 kMissing = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
}  // namespace

glm::mat4 Camera::view() const { return glm::lookAt(g(eye), g(target), g(up)); }

glm::mat4 Camera::projection(double aspect) const {
  if (ortho) {
    const float h = float(half_height), w = float(half_height * aspect);
    return glm::ortho(-w, w, -h, h, float(near), float(far));
  }
  return glm::perspective(float(fov * kPi / 180), float(aspect), float(near), float(far));
}

Eigen::Vector2d Camera::project(const Vec3& p, double aspect) const {
  const Vec3 f = forward(), r = right(), u = screen_up();
  const Vec3 d = p - eye;
  if (ortho) return Eigen::Vector2d(d.dot(r) / (half_height * aspect), d.dot(u) / half_height);
  const double depth = d.dot(f);
  const double t = std::tan(fov * kPi / 360);
  return Eigen::Vector2d(d.dot(r) / (depth * t * aspect), d.dot(u) / (depth * t));
}

double Camera::pixels_per_metre(int height) const {
  if (ortho) return 0.5 * height / half_height;
  return 0.5 * height / ((target - eye).norm() * std::tan(fov * kPi / 360));
}

void scene_axes(const Vec3& up, Vec3& right, Vec3& side) {
  const Vec3 u = up.normalized();
  Vec3 x = Vec3::UnitX() - u * u.x();
  if (x.norm() < 1e-6) x = Vec3::UnitY() - u * u.y();
  right = x.normalized();
  side = right.cross(u);
}

FramingPoints::FramingPoints(const Bounds& bounds) : box_(bounds) {
  if (box_.empty()) {
    box_.add(Vec3::Constant(-0.5));
    box_.add(Vec3::Constant(0.5));
  }
  const Vec3 c = (box_.hi - box_.lo).cwiseMax(1e-9) / kCells;
  cell_ = std::sqrt(std::max({c.x() * c.x() + c.y() * c.y(), c.y() * c.y() + c.z() * c.z(), c.x() * c.x() + c.z() * c.z()}));
}

void FramingPoints::add(const Vec3& p) {
  seen_.add(p);
  points_.push_back(p);
  dirty_ = true;
  if (points_.size() > 2 * kExact) reduce();
}

// Per axis a and per cell of the grid over the other two axes: the lowest and highest point along a.
void FramingPoints::reduce() const {
  reduced_ = true;
  dirty_ = false;
  const int n = kCells;
  std::vector<Vec3> lo(3 * n * n, kMissing), hi(3 * n * n, kMissing);
  const Vec3 size = (box_.hi - box_.lo).cwiseMax(1e-9);
  for (const Vec3& p : points_) {
    const Vec3 q = ((p - box_.lo).cwiseQuotient(size) * n).cwiseMax(0.0).cwiseMin(n - 1.0);
    for (int a = 0; a < 3; ++a) {
      const int u = (a + 1) % 3, v = (a + 2) % 3;
      const size_t k = size_t(a) * n * n + size_t(int(q[u])) * n + size_t(int(q[v]));
      if (std::isnan(lo[k].x()) || p[a] < lo[k][a]) lo[k] = p;
      if (std::isnan(hi[k].x()) || p[a] > hi[k][a]) hi[k] = p;
    }
  }
  points_.clear();
  for (const auto* list : {&lo, &hi})
    for (const Vec3& p : *list)
      if (!std::isnan(p.x())) points_.push_back(p);
  std::sort(points_.begin(), points_.end(), [](const Vec3& a, const Vec3& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  points_.erase(std::unique(points_.begin(), points_.end()), points_.end());
}

const std::vector<Vec3>& FramingPoints::points() const {
  if (dirty_ && points_.size() > kExact) reduce();
  return points_;
}

bool is_preset(const std::string& n) { return run_format::is_view_preset(n); }

namespace {

// Perspective: the eye on the line through the frame's centre, as near as every point fits
// |x| + rho <= kx depth and |y| + rho <= ky depth, moved sideways until the projected extremes
// are symmetric (a few alternations of the two steps; each step is exact).
void fit_perspective(Camera& cam, const std::vector<Vec3>& pts, const Vec3& f, const Vec3& r, const Vec3& u,
                     const Vec3& O, double kx, double ky, double rho, double size) {
  double x = 0, y = 0, z = 0;
  for (int iter = 0; iter < 8; ++iter) {
    z = 1e-3 * size;
    for (const Vec3& p : pts) {
      const Vec3 d = p - O;
      const double a = d.dot(r) - x, b = d.dot(u) - y, df = d.dot(f);
      z = std::max({z, (std::abs(a) + rho) / kx - df + rho, (std::abs(b) + rho) / ky - df + rho});
    }
    // The points whose projections are the extremes, and the sideways move that centres them.
    double ax_max = -1e300, ax_min = 1e300, ay_max = -1e300, ay_min = 1e300;
    double dx_max = 1, dx_min = 1, dy_max = 1, dy_min = 1;
    for (const Vec3& p : pts) {
      const Vec3 d = p - O;
      const double depth = d.dot(f) + z, a = (d.dot(r) - x) / depth, b = (d.dot(u) - y) / depth;
      if (a > ax_max) { ax_max = a; dx_max = depth; }
      if (a < ax_min) { ax_min = a; dx_min = depth; }
      if (b > ay_max) { ay_max = b; dy_max = depth; }
      if (b < ay_min) { ay_min = b; dy_min = depth; }
    }
    const double step_x = (ax_max + ax_min) / (1 / dx_max + 1 / dx_min);
    const double step_y = (ay_max + ay_min) / (1 / dy_max + 1 / dy_min);
    x += step_x;
    y += step_y;
    if (std::abs(step_x) + std::abs(step_y) < 1e-9 * size) break;
  }
  z = 1e-3 * size;   // the final distance for the final sideways position
  for (const Vec3& p : pts) {
    const Vec3 d = p - O;
    const double a = d.dot(r) - x, b = d.dot(u) - y, df = d.dot(f);
    z = std::max({z, (std::abs(a) + rho) / kx - df + rho, (std::abs(b) + rho) / ky - df + rho});
  }
  cam.target = O + x * r + y * u;
  cam.eye = cam.target - z * f;
}

void fit_ortho(Camera& cam, const std::vector<Vec3>& pts, const Vec3& f, const Vec3& r, const Vec3& u,
               const Vec3& O, double aspect, double keep, double rho, double size) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300, back = -1e300;
  for (const Vec3& p : pts) {
    const Vec3 d = p - O;
    x0 = std::min(x0, d.dot(r) - rho);
    x1 = std::max(x1, d.dot(r) + rho);
    y0 = std::min(y0, d.dot(u) - rho);
    y1 = std::max(y1, d.dot(u) + rho);
    back = std::max(back, -d.dot(f) + rho);
  }
  cam.ortho = true;
  cam.half_height = std::max({0.5 * (y1 - y0), 0.5 * (x1 - x0) / aspect, 1e-3 * size}) / keep;
  cam.target = O + 0.5 * (x0 + x1) * r + 0.5 * (y0 + y1) * u;
  cam.eye = cam.target - (back + 0.5 * size) * f;   // in front of every point
}

}  // namespace

Camera preset_camera(const std::string& preset, const FramingPoints& points, const Vec3& up, double aspect,
                     double fov, double margin) {
  Vec3 right, side;
  scene_axes(up, right, side);
  const Vec3 w = up.normalized();
  const bool ortho = preset.size() > 6 && preset.compare(preset.size() - 6, 6, "-ortho") == 0;
  const std::string name = ortho ? preset.substr(0, preset.size() - 6) : preset;
  Vec3 dir;   // from the target towards the eye
  Vec3 cam_up = w;
  if (name == "side") dir = side;
  else if (name == "front") dir = right;
  else if (name == "top") { dir = w; cam_up = -side; }
  else if (name == "iso" && !ortho) dir = (0.75 * right + 1.0 * side + 0.65 * w).normalized();
  else throw InputError("unknown camera preset \"" + preset + "\"");

  std::vector<Vec3> fallback;
  const std::vector<Vec3>* pts = &points.points();
  if (pts->empty()) {
    for (int k = 0; k < 8; ++k) fallback.emplace_back((k & 1) - 0.5, ((k >> 1) & 1) - 0.5, ((k >> 2) & 1) - 0.5);
    pts = &fallback;
  }
  Bounds b;
  for (const Vec3& p : *pts) b.add(p);
  const double size = std::max((b.hi - b.lo).norm(), 1e-6);
  Camera cam;
  cam.fov = fov;
  cam.up = cam_up;
  const Vec3 f = -dir, r = f.cross(cam_up).normalized(), u = r.cross(f);
  const double keep = 1 - 2 * margin, rho = points.cell();
  if (ortho) {
    fit_ortho(cam, *pts, f, r, u, b.centre(), aspect, keep, rho, size);
  } else {
    const double t = std::tan(fov * kPi / 360) * keep;
    fit_perspective(cam, *pts, f, r, u, b.centre(), t * aspect, t, rho, size);
  }
  fit_clip_planes(cam, b);
  return cam;
}

void fit_clip_planes(Camera& cam, const Bounds& bounds) {
  const double r = std::max(bounds.radius(), 1e-6);
  const double d = (bounds.empty() ? cam.target : bounds.centre()).operator-(cam.eye).norm();
  if (cam.ortho) {   // the eye stands in front of the bounds; the ground reaches far behind them
    cam.near = std::max(1e-6 * r, std::min(0.5 * (d - r), 0.1 * d));
    cam.far = d + 60 * r;
    return;
  }
  // Near enough that the ground under a low camera is not cut off at the bottom of the frame
  // (far/near stays below ~2000: fine for a 24-bit depth buffer).
  cam.near = std::max(std::min(d - 1.5 * r, 0.05 * d), std::max(0.005 * r, 1e-5));
  cam.far = d + 60 * r;
}

}  // namespace gimbal::render
