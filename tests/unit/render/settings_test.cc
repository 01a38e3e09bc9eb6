// Each render setting of the scene's render: block (docs/scene_format.md, "Render") changes the
// picture, against the default, in the way it says: one test per setting. The run directories are
// written here (a red box, a fixed camera), the pictures rendered as `gimbal render` would.
#include <gtest/gtest.h>

#include "render/strip.h"
#include "tests/unit/render/render_test_support.h"

namespace gimbal::render::test {
namespace {
using nlohmann::json;

json red_box() {
  return {{"name", "box"},
          {"visual", {{{"shape", "box"}, {"size", {0.5, 0.5, 0.5}}, {"color", {0.9, 0.1, 0.1, 1.0}}}}}};
}
json fixed_camera() {
  return {{"size", {160, 120}},
          {"views", {"cam"}},
          {"cameras", {{"cam", {{"position", {0, -3, 0.5}}, {"target", {0, 0, 0}}, {"up", {0, 0, 1}}, {"fov", 40}}}}}};
}
std::vector<std::string> columns() {
  std::vector<std::string> c = {"t"};
  for (const auto& s : body_columns("box")) c.push_back(s);
  return c;
}
// Three frames of the box moving along x (t = 0, 1/30, 2/30).
RunData run_with(const std::string& name, const json& render) {
  return read_run(write_run_dir("settings_" + name, tiny_model(name, {red_box()}, render), columns(),
                                {{0, 0, 0, 0, 1, 0, 0, 0}, {1.0 / 30, 0.3, 0, 0, 1, 0, 0, 0}, {2.0 / 30, 0.6, 0, 0, 1, 0, 0, 0}}));
}
// How `gimbal render` styles a frame from the run's settings.
Image render_as_cli(const RunData& run, int frame) {
  CaseRender opt;
  opt.style.overlay = false;
  opt.style.background = run.render.background;
  opt.style.ground = run.render.ground;
  opt.style.wireframe = run.render.wireframe;
  return render_run(run, frame, opt);
}
Eigen::Vector2d red_centroid(const Image& img) {
  Eigen::Vector2d sum(0, 0);
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const uint8_t* p = img.at(x, y);
      if (p[0] > 120 && p[0] > 2 * p[1] && p[0] > 2 * p[2]) {
        sum += Eigen::Vector2d(x, y);
        ++n;
      }
    }
  return n ? Eigen::Vector2d(sum / n) : Eigen::Vector2d(-1, -1);
}

TEST(RenderSettings, BackgroundColourFillsTheSky) {
  json r = fixed_camera();
  const Image sky = render_as_cli(run_with("bg_default", r), 0);
  r["background"] = "#204080";
  const Image colour = render_as_cli(run_with("bg_colour", r), 0);
  const uint8_t* p = colour.at(3, 3);   // above the horizon, nothing drawn there
  EXPECT_NEAR(p[0], 0x20, 2);
  EXPECT_NEAR(p[1], 0x40, 2);
  EXPECT_NEAR(p[2], 0x80, 2);
  EXPECT_GT(std::abs(int(sky.at(3, 3)[2]) - 0x80), 40);   // the default sky is not that colour
}

TEST(RenderSettings, FollowCameraTargetOffsetShiftsWhereItLooks) {
  // A camera following the box from 3 m in front; aiming 0.4 m above the box's CM puts the box
  // lower in the image (rows grow downwards), and the box stays put as it moves (it follows).
  json r = {{"size", {160, 120}}, {"views", {"chase"}},
            {"cameras", {{"chase", {{"follow", "box"}, {"offset", {0, -3, 0}}, {"up", {0, 0, 1}}, {"fov", 40}}}}}};
  const RunData centred = run_with("follow_centred", r);
  const Eigen::Vector2d c0 = red_centroid(render_as_cli(centred, 0)), c2 = red_centroid(render_as_cli(centred, 2));
  EXPECT_NEAR(c0.x(), 79.5, 1.5);
  EXPECT_NEAR(c0.y(), 59.5, 1.5);
  EXPECT_NEAR(c2.x(), c0.x(), 1.0);
  r["cameras"]["chase"]["target_offset"] = {0, 0, 0.4};
  const Eigen::Vector2d up = red_centroid(render_as_cli(run_with("follow_offset", r), 0));
  EXPECT_GT(up.y(), c0.y() + 15);
  EXPECT_NEAR(up.x(), c0.x(), 1.5);
}

TEST(RenderSettings, StripCountAndViewComeFromTheScene) {
  json r = fixed_camera();
  r["views"] = {"cam"};
  const RunData plain = run_with("strip_default", r);
  StripOptions o;
  o.tile_width = 80;
  o.tile_height = 60;
  o.output = gimbal::test::scratch_dir("settings_strip_out") / "default.png";
  const Image five = read_png(make_strip(plain, o));   // the default: 5 tiles (of a 3-frame run: 3)
  r["strip"] = {{"count", 2}, {"view", "top"}};
  const RunData two = run_with("strip_two", r);
  o.output = gimbal::test::scratch_dir("settings_strip_out2") / "two.png";
  const Image strip = read_png(make_strip(two, o));
  const int margin = 6;
  EXPECT_EQ(five.width, margin + 3 * (80 + margin));
  EXPECT_EQ(strip.width, margin + 2 * (80 + margin));
  // Tile 1 is the first frame seen from the top, not through the scene's camera.
  CaseRender top;
  top.view = "top";
  top.width = 80;
  top.height = 60;
  top.style.overlay = false;
  const Image alone = render_run(two, 0, top);
  Image tile(80, 60, 3);
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 80; ++x)
      for (int k = 0; k < 3; ++k) tile.at(x, y)[k] = strip.at(x + margin, y + margin)[k];
  EXPECT_EQ(tile.pixels, alone.pixels);
}

}  // namespace
}  // namespace gimbal::render::test
