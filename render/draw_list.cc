#include "render/draw_list.h"

#include <algorithm>
#include <cmath>

#include "render/draw_elements.h"
#include "render/draw_roads.h"

namespace gimbal::render {
namespace {

// Body b's geometry in body coordinates: its parts' box corners, named points, and the points of
// the joints and forces on it (what the ground placement must keep above the ground).
std::vector<std::vector<Vec3>> local_geometry(const SceneContext& ctx, const std::vector<std::vector<BodyPart>>& parts) {
  const RunData& run = *ctx.run;
  std::vector<std::vector<Vec3>> out(run.bodies.size());
  for (size_t b = 0; b < parts.size(); ++b) {
    out[b].push_back(Vec3::Zero());
    for (const BodyPart& p : parts[b]) part_corners(p, glm::mat4(1.0f), [&](const Vec3& q) { out[b].push_back(q); });
    for (const auto& [name, q] : run.bodies[b].points) out[b].push_back(q);
  }
  auto add = [&](const std::string& body, const Vec3& q) {
    const int b = run.body_index(body);
    if (b >= 0) out[size_t(b)].push_back(q);
  };
  for (const JointSpec& j : run.joints) {
    add(j.body1, j.point1);
    add(j.body2, j.point2);
  }
  for (const ForceSpec& f : run.forces) {
    add(f.body1, f.point1);
    if (!f.body2.empty()) add(f.body2, f.point2);
  }
  return out;
}

// The ground's geometry in global coordinates: its visuals and the joint points fixed to it.
std::vector<Vec3> fixed_geometry(const SceneContext& ctx, const std::vector<BodyPart>& ground) {
  std::vector<Vec3> out;
  for (const BodyPart& p : ground) part_corners(p, glm::mat4(1.0f), [&](const Vec3& q) { out.push_back(q); });
  for (const JointSpec& j : ctx.run->joints) {
    if (ctx.run->body_index(j.body1) < 0) out.push_back(j.point1);
    if (ctx.run->body_index(j.body2) < 0) out.push_back(j.point2);
  }
  return out;
}

}  // namespace

glm::vec4 palette_color(int i) {
  // Blue, orange, green, red, purple, yellow-brown, teal: distinct hue and lightness.
  static const glm::vec4 kPalette[] = {
      {0.20f, 0.42f, 0.72f, 1}, {0.93f, 0.55f, 0.17f, 1}, {0.30f, 0.65f, 0.33f, 1}, {0.78f, 0.22f, 0.22f, 1},
      {0.52f, 0.38f, 0.70f, 1}, {0.70f, 0.58f, 0.28f, 1}, {0.22f, 0.62f, 0.65f, 1}};
  return kPalette[i % 7];
}

glm::mat4 to_glm(const Vec3& r, const Mat3& A) {
  glm::mat4 m(1.0f);
  for (int c = 0; c < 3; ++c)
    for (int rr = 0; rr < 3; ++rr) m[c][rr] = float(A(rr, c));
  m[3] = glm::vec4(float(r.x()), float(r.y()), float(r.z()), 1.0f);
  return m;
}

SceneBuilder::SceneBuilder(const RunData& run, MeshLibrary& meshes, const SceneOptions& options)
    : run_(&run), poses_(run), framing_(Bounds{}) {
  context_.run = &run;
  context_.meshes = &meshes;
  context_.poses = &poses_;
  context_.options = options;
  auto parts = body_parts(context_);
  auto ground = ground_parts(context_);
  ground_ = place_ground(run, local_geometry(context_, parts), fixed_geometry(context_, ground), poses_,
                         lowest_road_point(run.roads, run.up));

  // The scene's size (springs, arrows and markers scale with it): the bodies' motion bounds.
  elements_.push_back(make_bodies(context_, std::move(parts), std::move(ground)));
  elements_.push_back(make_flexible(context_));
  Bounds bodies;
  const PointSink add_body = [&](const Vec3& p) { bodies.add(p); };
  for (int f = 0; f < run.frames(); ++f)
    for (const auto& e : elements_) e->frame_points(f, add_body);
  if (bodies.empty()) bodies = ground_.envelope;
  context_.size = std::max((bodies.hi - bodies.lo).norm(), 1e-6);

  elements_.push_back(make_links(context_));
  // the roads' side walls reach just below the plane, so no gap shows where they meet it
  if (!run.roads.empty()) elements_.push_back(make_roads(context_, ground_.height - 1e-3 * ground_.scale));
  if (options.show_joints) elements_.push_back(make_joint_markers(context_));
  if (options.show_forces && run.outputs) {
    const double fmax = largest_reaction(run);
    force_scale_ = options.force_scale.value_or(fmax > 0 ? 0.25 * context_.size / fmax : 0);
    if (force_scale_ > 0) elements_.push_back(make_arrows(context_, force_scale_));
  }
  if (options.trails) elements_.push_back(make_trails(context_));

  // What the presets frame: every element's points over all frames (two passes: the first finds
  // the box the reduced point set is binned in).
  Bounds all = bodies;
  const PointSink add_all = [&](const Vec3& p) { all.add(p); };
  for (int f = 0; f < run.frames(); ++f)
    for (size_t k = 2; k < elements_.size(); ++k) elements_[k]->frame_points(f, add_all);
  framing_ = FramingPoints(all);
  const PointSink add_framed = [&](const Vec3& p) { framing_.add(p); };
  for (int f = 0; f < run.frames(); ++f)
    for (const auto& e : elements_) e->frame_points(f, add_framed);
}

SceneBuilder::~SceneBuilder() = default;

Camera SceneBuilder::preset(const std::string& name, double aspect) const {
  for (const auto& [key, cam] : presets_)
    if (key.first == name && key.second == aspect) return cam;
  Camera cam = preset_camera(name, framing_, run_->up, aspect);
  fit_clip_planes(cam, view_bounds());
  presets_.push_back({{name, aspect}, cam});
  return cam;
}

Bounds SceneBuilder::view_bounds() const {
  Bounds b = ground_.envelope;
  b.add(framing_.bounds());
  return b;
}

void SceneBuilder::build(int frame, FrameScene& out) const {
  out.clear();
  out.time = run_->time(frame);
  for (const auto& e : elements_) e->build(frame, out);
}

}  // namespace gimbal::render
