// The flexible-body drawing (render/draw_elements.cc, `Flexible`; docs/render.md, "Flexible
// bodies"): the deformation is magnified about the rigid motion that fits it at the supports. A
// beam of 5 nodes along x, clamped to the ground at node 0, with one mode whose shape moves the
// clamp too (a free-free-like mode: the frame absorbs it). At K = 1 the nodes are drawn where the
// solver has them; at K = 50 the clamp keeps its place and slope and the tip's deflection from the
// clamp's tangent is 50 times the true one; a beam with no support is magnified about its frame.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "common/run_format.h"
#include "render/draw_elements.h"
#include "render/run_reader.h"

namespace gimbal::render {
namespace {

constexpr double kQ = 0.01;  // the modal coordinate

RunData beam_run(bool clamped) {
  RunData run;
  BodySpec b;
  b.name = "beam";
  run.bodies.push_back(b);
  FlexSpec f;
  f.name = "beam";
  f.frame_body = "beam";
  std::vector<Vec3> mode, rotation;
  for (int n = 0; n < 5; ++n) {
    const double x = 0.5 * n;
    f.nodes.emplace_back(x, 0, 0);
    // z = 0.2 − 0.4 x + x² (the clamp at x = 0 moves by 0.2 and turns by −0.4 per unit q)
    mode.emplace_back(0, 0, 0.2 - 0.4 * x + x * x);
    rotation.emplace_back(0, -(-0.4 + 2 * x), 0);  // θ_y = −dz/dx
    if (n) f.elements.emplace_back(n - 1, n);
  }
  f.modes.push_back(mode);
  f.rotations.push_back(rotation);
  run.flexible.push_back(f);
  if (clamped) {
    JointSpec j;
    j.name = "clamp";
    j.type = "fixed";
    j.body1 = "ground";
    j.body2 = "beam";
    run.joints.push_back(j);
  }
  Table& t = run.trajectory;
  t.columns = {"t"};
  for (int k = 0; k < 7; ++k) t.columns.push_back(run_format::pose_column("beam", k));
  t.columns.push_back(run_format::modal_column("beam", 0));
  t.values = {0, 0, 0, 0, 1, 0, 0, 0, kQ};  // frame at the origin, global axes
  t.rows = 1;
  return run;
}

// The drawn nodes: each node's eight frame points are centred on it.
std::vector<Vec3> drawn_nodes(const RunData& run, double magnify) {
  const PoseTable poses(run);
  SceneContext ctx;
  ctx.run = &run;
  ctx.poses = &poses;
  ctx.options.magnify = magnify;
  ctx.size = 2;
  std::vector<Vec3> pts;
  make_flexible(ctx)->frame_points(0, [&](const Vec3& p) { pts.push_back(p); });
  std::vector<Vec3> nodes;
  for (size_t i = 0; i + 8 <= pts.size(); i += 8) {
    Vec3 c = Vec3::Zero();
    for (size_t k = 0; k < 8; ++k) c += pts[i + k] / 8.0;
    nodes.push_back(c);
  }
  return nodes;
}

double true_z(double x) { return kQ * (0.2 - 0.4 * x + x * x); }

TEST(FlexibleDraw, TrueShapeAtMagnifyOne) {
  const std::vector<Vec3> n = drawn_nodes(beam_run(true), 1);
  ASSERT_EQ(n.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(n[size_t(k)].z(), true_z(0.5 * k), 1e-12) << k;
}

TEST(FlexibleDraw, AClampKeepsItsPlaceAndSlopeWhenMagnified) {
  const std::vector<Vec3> n = drawn_nodes(beam_run(true), 50);
  ASSERT_EQ(n.size(), 5u);
  // the clamp at its true place, the first element at its true slope (−0.4 q)
  EXPECT_NEAR(n[0].z(), true_z(0), 1e-12);
  // each node: the clamp's tangent line plus 50 times the true bending from it (q x²)
  for (int k = 0; k < 5; ++k) {
    const double x = 0.5 * k;
    EXPECT_NEAR(n[size_t(k)].z(), true_z(0) - 0.4 * kQ * x + 50 * kQ * x * x, 1e-12) << k;
  }
}

TEST(FlexibleDraw, AFreeBodyIsMagnifiedAboutItsFrame) {
  const std::vector<Vec3> n = drawn_nodes(beam_run(false), 50);
  ASSERT_EQ(n.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(n[size_t(k)].z(), 50 * true_z(0.5 * k), 1e-12) << k;
}

}  // namespace
}  // namespace gimbal::render
