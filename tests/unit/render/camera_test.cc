// Cameras: look-at conventions, the presets framing a box with every corner in view, follow cameras.
#include <gtest/gtest.h>

#include "common/errors.h"
#include "render/camera.h"
#include "render/draw_list.h"
#include "render/view.h"
#include "tests/unit/render/render_test_support.h"

namespace gimbal::render::test {
namespace {

Bounds box(Vec3 lo, Vec3 hi) {
  Bounds b;
  b.add(lo);
  b.add(hi);
  return b;
}

// The 8 corners of a box as points to frame.
FramingPoints corners(const Bounds& b) {
  FramingPoints pts(b);
  for (int k = 0; k < 8; ++k)
    pts.add(Vec3((k & 1) ? b.hi.x() : b.lo.x(), (k & 2) ? b.hi.y() : b.lo.y(), (k & 4) ? b.hi.z() : b.lo.z()));
  return pts;
}

// Every corner of b projects inside the frame less the presets' margin, and some corner comes close
// to that margin (tight framing, centred).
void expect_framed(const Camera& cam, const Bounds& b, double aspect) {
  double extent = 0;
  for (int k = 0; k < 8; ++k) {
    const Vec3 p((k & 1) ? b.hi.x() : b.lo.x(), (k & 2) ? b.hi.y() : b.lo.y(), (k & 4) ? b.hi.z() : b.lo.z());
    const Eigen::Vector2d ndc = cam.project(p, aspect);
    EXPECT_LE(std::abs(ndc.x()), 1.0 - 2 * kFramingMargin + 1e-9);
    EXPECT_LE(std::abs(ndc.y()), 1.0 - 2 * kFramingMargin + 1e-9);
    extent = std::max({extent, std::abs(ndc.x()), std::abs(ndc.y())});
    EXPECT_GT((p - cam.eye).dot(cam.forward()), cam.near);   // in front of the near plane
    EXPECT_LT((p - cam.eye).dot(cam.forward()), cam.far);
  }
  EXPECT_GT(extent, 1.0 - 2 * kFramingMargin - 1e-3);  // tight framing, not a tiny object in the middle
}

TEST(Camera, SceneAxesForZUpAndYUp) {
  Vec3 right, side;
  scene_axes(Vec3::UnitZ(), right, side);
  EXPECT_TRUE(right.isApprox(Vec3::UnitX()));
  EXPECT_TRUE(side.isApprox(-Vec3::UnitY()));  // a side view looks from -y along +y
  scene_axes(Vec3::UnitY(), right, side);
  EXPECT_TRUE(right.isApprox(Vec3::UnitX()));
  EXPECT_TRUE(side.isApprox(Vec3::UnitZ()));   // planar x-y motion seen from +z
}

TEST(Camera, PresetsFrameTheBoundsForAnyAspect) {
  const Bounds b = box(Vec3(-1, -0.2, 0), Vec3(3, 0.5, 1.2));
  for (const char* name : {"side", "front", "top", "iso", "side-ortho", "front-ortho", "top-ortho"})
    for (double aspect : {16.0 / 9, 1.0, 0.5}) {
      SCOPED_TRACE(std::string(name) + " aspect " + std::to_string(aspect));
      expect_framed(preset_camera(name, corners(b), Vec3::UnitZ(), aspect), b, aspect);
      expect_framed(preset_camera(name, corners(b), Vec3::UnitY(), aspect), b, aspect);
    }
}

TEST(Camera, SideViewPutsRightOnTheRightAndUpOnTop) {
  const Bounds b = box(Vec3(-1, -1, -1), Vec3(1, 1, 1));
  const Camera side = preset_camera("side", corners(b), Vec3::UnitZ(), 1.0);
  EXPECT_GT(side.project(Vec3(0.5, 0, 0), 1.0).x(), 0.1);
  EXPECT_GT(side.project(Vec3(0, 0, 0.5), 1.0).y(), 0.1);
  const Camera top = preset_camera("top", corners(b), Vec3::UnitZ(), 1.0);
  EXPECT_GT(top.project(Vec3(0.5, 0, 0), 1.0).x(), 0.1);
  EXPECT_GT(top.project(Vec3(0, 0.5, 0), 1.0).y(), 0.1);  // north (+y) up in a plan view
  EXPECT_THROW(preset_camera("diagonal", corners(b), Vec3::UnitZ(), 1.0), InputError);
}

TEST(Camera, FlatMotionStillFrames) {
  const Bounds b = box(Vec3(0, 0, 0), Vec3(2, 1, 0));  // zero thickness
  expect_framed(preset_camera("side", corners(b), Vec3::UnitZ(), 1.5), b, 1.5);
}

TEST(Camera, FollowCameraTracksTheBody) {
  const RunData run = read_run(case_dir("partial"));
  MeshLibrary meshes;
  const SceneBuilder scene(run, meshes, {});
  const Camera c0 = resolve_camera("chase", scene, 0, 1.0), c7 = resolve_camera("chase", scene, 7, 1.0);
  const PoseTable poses(run);
  EXPECT_TRUE(c0.target.isApprox(poses.pose("cart", 0).r));
  EXPECT_TRUE(c7.target.isApprox(poses.pose("cart", 7).r));
  EXPECT_TRUE((c7.eye - c7.target).isApprox(Vec3(-1.2, -1.5, 0.9)));
  EXPECT_THROW(resolve_camera("nope", scene, 0, 1.0), InputError);
}

TEST(Camera, MotionBoundsCoverAllFrames) {
  const RunData run = read_run(case_dir("panels"));   // a block sliding 0 -> 1 m along x
  MeshLibrary meshes;
  const SceneBuilder scene(run, meshes, {});
  EXPECT_NEAR(scene.motion_bounds().lo.x(), -0.2, 1e-6);
  EXPECT_NEAR(scene.motion_bounds().hi.x(), 2.0 * 15 / 30 + 0.2, 1e-6);
  EXPECT_NEAR(scene.ground().height, 0.0, 0.01);    // the block rests on z = 0
}

}  // namespace
}  // namespace gimbal::render::test
