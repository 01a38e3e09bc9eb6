#pragma once
// Cameras: look-at with a vertical field of view or orthographic, the presets (side, front, top,
// iso and the orthographic side-ortho, front-ortho, top-ortho) framing a set of points tightly,
// and the clip planes. Pure math (no GL).
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "common/math/types.h"

namespace gimbal::render {

struct Bounds {
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  bool empty() const { return lo.x() > hi.x(); }
  void add(const Vec3& p) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  void add(const Bounds& b) { if (!b.empty()) { add(b.lo); add(b.hi); } }
  Vec3 centre() const { return 0.5 * (lo + hi); }
  double radius() const { return empty() ? 0 : 0.5 * (hi - lo).norm(); }
};

struct Camera {
  Vec3 eye = Vec3(0, -3, 1), target = Vec3::Zero(), up = Vec3::UnitZ();
  double fov = 40;                // vertical, degrees (perspective)
  bool ortho = false;
  double half_height = 1;         // orthographic: half the view's height, metres
  double near = 0.01, far = 100;

  Vec3 forward() const { return (target - eye).normalized(); }
  Vec3 right() const { return forward().cross(up).normalized(); }
  Vec3 screen_up() const { return right().cross(forward()); }
  glm::mat4 view() const;
  glm::mat4 projection(double aspect) const;
  // Normalized device coordinates (x right, y up, in [-1, 1] when visible) of a world point.
  Eigen::Vector2d project(const Vec3& p, double aspect) const;
  // Pixels per metre of a length across the view at the target's depth, for a view `height` pixels high.
  double pixels_per_metre(int height) const;
};

// The horizontal "right" axis and the axis a side view looks along, for a given up direction:
// right = x projected perpendicular to up (y if up is along x); side = right x up.
void scene_axes(const Vec3& up, Vec3& right, Vec3& side);

// Points that must be in view, reduced as they come: per axis and per cell of a grid over the
// other two axes, only the lowest and highest point are kept. A point dropped lies within one cell
// of a kept one, so framing the kept points frames every point to within cell() (the framing adds
// that to its margin). Exact while fewer than kExact points came in.
class FramingPoints {
 public:
  static constexpr int kCells = 96;
  static constexpr size_t kExact = 200000;
  explicit FramingPoints(const Bounds& bounds);   // a box that holds every point to come
  void add(const Vec3& p);
  const std::vector<Vec3>& points() const;        // reduced on first call after adds
  double cell() const { return reduced_ ? cell_ : 0; }
  const Bounds& bounds() const { return seen_; }

 private:
  void reduce() const;
  Bounds box_, seen_;
  double cell_ = 0;
  mutable std::vector<Vec3> points_;
  mutable bool reduced_ = false, dirty_ = false;
};

bool is_preset(const std::string& name);  // side front top iso side-ortho front-ortho top-ortho
// The fraction of the frame's width and height kept free on each side by the presets.
constexpr double kFramingMargin = 0.05;
// A preset camera looking at the points from its direction, as close as all of them fit the frame
// with `margin` free on each side, centred; fixed for the whole run.
Camera preset_camera(const std::string& name, const FramingPoints& points, const Vec3& up, double aspect,
                     double fov = 30, double margin = kFramingMargin);
// Sets near/far so that the bounds are inside the depth range, and the ground far beyond them.
void fit_clip_planes(Camera& cam, const Bounds& bounds);

}  // namespace gimbal::render
