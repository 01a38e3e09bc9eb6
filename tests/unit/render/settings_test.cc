// Each render setting of the scene's render: block (docs/scene_format.md, "Render") changes the
// picture, against the default, in the way it says: one test per setting (size, views, cameras,
// magnify, background, ground, shadows, wireframe, show_joints, show_forces, force_scale, trails,
// plots, strip), and the roads of model.json draw real geometry. The run directories are written here (a red box, a fixed camera) and rendered
// through render_frames, as `gimbal render` does.
#include <gtest/gtest.h>

#include "render/camera.h"
#include "render/draw_roads.h"
#include "render/frames.h"
#include "render/plot.h"
#include "render/strip.h"
#include "render/view.h"
#include "tests/unit/render/render_test_support.h"

namespace gimbal::render::test {
namespace {
using nlohmann::json;
namespace fs = std::filesystem;

json fixed_camera() {
  return {{"size", {160, 120}},
          {"views", {"cam"}},
          {"cameras", {{"cam", {{"position", {0, -3, 0.5}}, {"target", {0, 0, 0}}, {"up", {0, 0, 1}}, {"fov", 40}}}}}};
}
// Three frames of the box moving along x (t = 0, 1/30, 2/30).
RunData run_with(const std::string& name, const json& render) {
  return read_run(write_run_dir("settings_" + name, tiny_model(name, {red_box()}, render), box_columns(),
                                {{0, 0, 0, 0, 1, 0, 0, 0}, {1.0 / 30, 0.3, 0, 0, 1, 0, 0, 0}, {2.0 / 30, 0.6, 0, 0, 1, 0, 0, 0}}));
}
// Frame `frame` as `gimbal render` writes it (render_frames, overlay off).
Image render_as_cli(const RunData& run, int frame) {
  RenderOptions o;
  o.overlay = false;
  o.quiet = true;
  o.from = o.to = run.time(frame);
  o.out_dir = gimbal::test::scratch_dir("settings_frames_" + run.name);
  const RenderReport r = render_frames(run, o);
  return read_png(r.folders.at(0) / "000000.png");
}
int count_pixels(const Image& img, const std::function<bool(const uint8_t*)>& pred) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += pred(img.at(x, y)) ? 1 : 0;
  return n;
}
bool differ(const Image& a, const Image& b) { return a.width != b.width || a.height != b.height || a.pixels != b.pixels; }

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

TEST(RenderSettings, SizeIsTheFrameSize) {
  json r = fixed_camera();
  r["size"] = {96, 64};
  const Image img = render_as_cli(run_with("size", r), 0);
  EXPECT_EQ(img.width, 96);
  EXPECT_EQ(img.height, 64);
}

TEST(RenderSettings, ViewsSideBySideArePanels) {
  json r = fixed_camera();
  const Image one = render_as_cli(run_with("views_one", r), 0);
  r["views"] = {"cam", "top"};
  const Image two = render_as_cli(run_with("views_two", r), 0);
  // Two panels of half the width: the box appears in each half.
  auto red = [](const uint8_t* p) { return p[0] > 120 && p[0] > 2 * p[1] && p[0] > 2 * p[2]; };
  int left = 0, right = 0;
  for (int y = 0; y < two.height; ++y)
    for (int x = 0; x < two.width; ++x) (x < two.width / 2 ? left : right) += red(two.at(x, y)) ? 1 : 0;
  EXPECT_GT(left, 50);
  EXPECT_GT(right, 50);
  EXPECT_TRUE(differ(one, two));
}

TEST(RenderSettings, CamerasPlaceTheView) {
  json r = fixed_camera();
  const Eigen::Vector2d centred = red_centroid(render_as_cli(run_with("cam_default", r), 0));
  r["cameras"]["cam"]["target"] = {0.5, 0, 0};   // looking to the right of the box: it moves left
  const Eigen::Vector2d moved = red_centroid(render_as_cli(run_with("cam_target", r), 0));
  EXPECT_LT(moved.x(), centred.x() - 15);
}

TEST(RenderSettings, BackgroundPlainIsWhite) {
  json r = fixed_camera();
  r["background"] = "plain";
  const uint8_t* p = render_as_cli(run_with("bg_plain", r), 0).at(3, 3);
  EXPECT_GE(std::min({p[0], p[1], p[2]}), 253);
}

TEST(RenderSettings, GroundOffLeavesTheBackgroundBelowTheHorizon) {
  json r = fixed_camera();
  const Image with = render_as_cli(run_with("ground_on", r), 0);
  r["ground"] = false;
  const Image without = render_as_cli(run_with("ground_off", r), 0);
  // Bottom corner: the grid's light grey floor with the ground, the horizon colour without.
  const uint8_t* g = with.at(2, with.height - 3);
  const uint8_t* h = without.at(2, without.height - 3);
  EXPECT_TRUE(differ(with, without));
  EXPECT_GT(int(h[2]) - int(h[0]), int(g[2]) - int(g[0]));   // the horizon is bluer than the floor
}

TEST(RenderSettings, ShadowsDarkenTheGround) {
  json r = fixed_camera();
  r["shadows"] = true;
  const Image on = render_as_cli(run_with("shadows_on", r), 0);
  r["shadows"] = false;
  const Image off = render_as_cli(run_with("shadows_off", r), 0);
  auto grey = [](const uint8_t* p) { return std::abs(int(p[0]) - int(p[1])) < 4 && std::abs(int(p[1]) - int(p[2])) < 6; };
  int darker = 0, lighter = 0;   // ground pixels, shadowed or not
  for (int y = on.height / 2; y < on.height; ++y)
    for (int x = 0; x < on.width; ++x)
      if (grey(on.at(x, y)) && grey(off.at(x, y))) {
        darker += on.at(x, y)[0] + 20 < off.at(x, y)[0] ? 1 : 0;
        lighter += on.at(x, y)[0] > off.at(x, y)[0] + 2 ? 1 : 0;
      }
  EXPECT_GT(darker, 20);    // a shadow on the ground
  EXPECT_EQ(lighter, 0);    // and nothing brighter
}

TEST(RenderSettings, WireframeDrawsEdgesOnly) {
  json r = fixed_camera();
  auto red = [](const uint8_t* p) { return p[0] > 120 && p[0] > 2 * p[1] && p[0] > 2 * p[2]; };
  const int solid = count_pixels(render_as_cli(run_with("wire_off", r), 0), red);
  r["wireframe"] = true;
  const int wire = count_pixels(render_as_cli(run_with("wire_on", r), 0), red);
  EXPECT_GT(wire, 10);
  EXPECT_LT(wire, solid / 2);
}

// A blue box hinged to the ground at its top face, with the joint's reaction in outputs.csv
// (9.81 N up), seen from 1.8 m at 480x360.
RunData hinged(const std::string& name, json render) {
  render["cameras"]["cam"] = {{"position", {0, -1.8, 0.3}}, {"target", {0, 0, 0.2}}, {"up", {0, 0, 1}}, {"fov", 40}};
  render["shadows"] = false;   // the shadow map is fitted to what is drawn: markers and arrows move it
  render["size"] = {480, 360};
  json box = red_box();
  box["visual"][0]["color"] = {0.15, 0.25, 0.8, 1.0};
  json model = tiny_model(name, {box}, render);
  model["joints"] = {{{"name", "pin"}, {"type", "revolute"}, {"body1", "ground"}, {"body2", "box"},
                      {"point1", {0, 0, 0.25}}, {"point2", {0, 0, 0.25}}, {"axis1", {0, 1, 0}}, {"axis2", {0, 1, 0}}}};
  const fs::path dir = write_run_dir("settings_" + name, model, box_columns(),
                                     {{0, 0, 0, 0, 1, 0, 0, 0}, {1.0 / 30, 0, 0, 0, 1, 0, 0, 0}});
  std::ofstream(dir / "outputs.csv") << "t,pin.fx,pin.fy,pin.fz,pin.tx,pin.ty,pin.tz,constraint_error\n"
                                        "0,0,0,9.81,0,0,0,0\n0.033333333333333333,0,0,9.81,0,0,0,0\n";
  return read_run(dir);
}

// The reaction arrows' orange-red (draw_elements.cc kArrowColor, lit).
bool arrow_coloured(const uint8_t* p) {
  return p[0] > 140 && p[0] > p[1] + 70 && p[1] > p[2] && p[1] > 25;
}

TEST(RenderSettings, ShowJointsDrawsMarkers) {
  json r = fixed_camera();
  const RunData off_run = hinged("joints_off", r);
  const Image off = render_as_cli(off_run, 0);
  r["show_joints"] = true;
  const Image on = render_as_cli(hinged("joints_on", r), 0);
  // The marker (a dark ball and the hinge's axis) at the joint's place in the image, nothing else.
  const Eigen::Vector2d pin = [&] {
    MeshLibrary meshes;
    const SceneBuilder scene(off_run, meshes, {});
    const Camera cam = resolve_camera("cam", scene, 0, double(off.width) / off.height);
    const Eigen::Vector2d ndc = cam.project(Vec3(0, 0, 0.25), double(off.width) / off.height);
    return Eigen::Vector2d((ndc.x() + 1) / 2 * off.width, (1 - ndc.y()) / 2 * off.height);
  }();
  int near = 0, far = 0;
  for (int y = 0; y < on.height; ++y)
    for (int x = 0; x < on.width; ++x) {
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(on.at(x, y)[c]) - int(off.at(x, y)[c])));
      if (d <= 30) continue;
      ((Eigen::Vector2d(x, y) - pin).norm() < 16 ? near : far) += 1;
    }
  EXPECT_GT(near, 8);
  EXPECT_EQ(far, 0);
}

TEST(RenderSettings, ShowForcesDrawsReactionArrowsAndTheirScale) {
  json r = fixed_camera();
  const int off = count_pixels(render_as_cli(hinged("forces_off", r), 0), arrow_coloured);
  EXPECT_EQ(off, 0);
  r["show_forces"] = true;
  EXPECT_GT(count_pixels(render_as_cli(hinged("forces_on", r), 0), arrow_coloured), 100);
  // With the overlay, a legend: an arrow of the same colour in the bottom-right corner.
  const RunData run = hinged("forces_legend", r);
  RenderOptions o;
  o.quiet = true;
  o.to = 0;
  o.out_dir = gimbal::test::scratch_dir("settings_frames_legend");
  const Image on = read_png(render_frames(run, o).folders.at(0) / "000000.png");
  int legend = 0;
  for (int y = on.height * 3 / 4; y < on.height; ++y)
    for (int x = on.width / 2; x < on.width; ++x) legend += arrow_coloured(on.at(x, y)) ? 1 : 0;
  EXPECT_GT(legend, 10);
}

TEST(RenderSettings, ForceScaleSetsTheArrowLength) {
  json r = fixed_camera();
  r["show_forces"] = true;
  r["force_scale"] = 0.02;   // 9.81 N: a 0.2 m arrow
  const int short_arrow = count_pixels(render_as_cli(hinged("fscale_short", r), 0), arrow_coloured);
  r["force_scale"] = 0.05;   // 0.5 m
  const int long_arrow = count_pixels(render_as_cli(hinged("fscale_long", r), 0), arrow_coloured);
  EXPECT_GT(long_arrow, short_arrow * 3 / 2);
}

TEST(RenderSettings, TrailsDrawThePath) {
  json r = fixed_camera();
  auto trail = [](const uint8_t* p) { return p[1] > p[0] + 60 && p[1] > p[2] + 60; };
  const int off = count_pixels(render_as_cli(run_with("trail_off", r), 2), trail);
  r["trails"] = {{{"body", "box"}, {"point", {0, 0, 0.3}}, {"color", {0.1, 0.8, 0.1, 1.0}}}};
  const int on = count_pixels(render_as_cli(run_with("trail_on", r), 2), trail);
  EXPECT_GT(on, off + 10);
}

TEST(RenderSettings, MagnifyScalesTheDeformation) {
  const RunData flex = read_run(case_dir("flexible"));   // render.magnify 20
  RunData unmagnified = flex;
  unmagnified.render.magnify = 1;
  EXPECT_TRUE(differ(render_as_cli(flex, 3), render_as_cli(unmagnified, 3)));
}

// A camera's own magnify overrides render.magnify for its views: the picture is that of
// render.magnify set to the camera's factor, pixel for pixel.
TEST(RenderSettings, CameraMagnifyOverridesTheBlocks) {
  RunData flex = read_run(case_dir("flexible"));   // render.magnify 20, view "front" (a camera)
  flex.name += "-camera-reference";   // render_as_cli's folder: not MagnifyScalesTheDeformation's (ctest -j)
  RunData through_camera = flex;
  through_camera.name = flex.name + "-own";
  through_camera.render.magnify = 1;
  through_camera.render.cameras.at("front").magnify = 20;
  EXPECT_DOUBLE_EQ(view_magnify(through_camera, "front", std::nullopt), 20);
  EXPECT_DOUBLE_EQ(view_magnify(through_camera, "front", 3.0), 3);   // --magnify wins
  EXPECT_FALSE(differ(render_as_cli(flex, 3), render_as_cli(through_camera, 3)));
  // and it survives model.json
  const CameraSetting back = render_settings_from_json(to_json(through_camera.render)).cameras.at("front");
  EXPECT_EQ(back.magnify, std::optional<double>(20));
}

TEST(RenderSettings, PlotsAreDrawnByGimbalRun) {
  const RunData run = hinged("plots", fixed_camera());
  PlotOptions o;
  o.y = {"pin.fz"};
  o.name = "pin";
  const Image plot = read_png(make_plot(run, o));
  EXPECT_EQ(plot.width, 1000);
}

TEST(RenderSettings, StripGridAndCaption) {
  json r = fixed_camera();
  r["strip"] = {{"count", 3}, {"grid", {3, 1}}, {"caption", "three frames"}};
  StripOptions o;
  o.tile_width = 80;
  o.tile_height = 60;
  o.output = gimbal::test::scratch_dir("settings_strip_grid") / "grid.png";
  const Image column = read_png(make_strip(run_with("strip_grid", r), o));
  const int margin = 6, label = text_height(1) + 2;
  EXPECT_EQ(column.width, margin + 80 + margin);   // one column
  EXPECT_EQ(column.height, margin + 3 * (60 + label + margin) + text_height(2) + margin);   // three rows and the caption
  int ink = 0;   // the caption's dark text in the last line
  for (int y = column.height - text_height(2) - margin; y < column.height; ++y)
    for (int x = 0; x < column.width; ++x) ink += column.at(x, y)[0] < 60 ? 1 : 0;
  EXPECT_GT(ink, 20);
}

// A road under the box (docs/run_directory.md, "Roads"), its surface sampled as the solver samples
// it: z = −0.25 (the box's bottom) plus a ramp across the whole width (up 0.2 m over ξ 0.5 … 0.9,
// a plateau to 1.5, down to 1.9) and a 1 − cos bump of 0.15 m over ξ −1.5 … −1.0 in the lane
// |η| ≤ 0.3, with a pair of samples 4e-5 m either side of the lane's edges (its vertical walls).
json road_json() {
  std::vector<double> xi, eta = {-0.6, -0.3 - 4e-5, -0.3 + 4e-5, 0, 0.3 - 4e-5, 0.3 + 4e-5, 0.6};
  for (int i = 0; i <= 80; ++i) xi.push_back(-2 + 0.05 * i);
  json height = json::array();
  for (double x : xi) {
    json row = json::array();
    for (double y : eta) {
      double h = 0.2 * std::clamp(std::min((x - 0.5) / 0.4, (1.9 - x) / 0.4), 0.0, 1.0);
      if (std::abs(y) <= 0.3 && x >= -1.5 && x <= -1.0) h += 0.075 * (1 - std::cos(2 * M_PI * (x + 1.5) / 0.5));
      row.push_back(h);
    }
    height.push_back(row);
  }
  return {{"name", "lane"}, {"base", "flat"}, {"source", ""}, {"origin", {0, 0, -0.25}},
          {"axes", {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, {"along", {-2, 2}}, {"across", {-0.6, 0.6}},
          {"obstacles",
           {{{"type", "bump"}, {"at", -1.5}, {"length", 0.5}, {"height", 0.15}, {"top", nullptr}, {"lateral", {-0.3, 0.3}}},
            {{"type", "ramp"}, {"at", 0.5}, {"length", 0.4}, {"height", 0.2}, {"top", 0.6}, {"lateral", {nullptr, nullptr}}}}},
          {"surface", {{"xi", xi}, {"eta", eta}, {"height", height}}}};
}

TEST(RenderSettings, RoadsAreDrawnAsGeometryOnTheGround) {
  const json r = fixed_camera();
  const Image bare = render_as_cli(run_with("road_none", r), 0);
  json model = tiny_model("road", {red_box()}, r);
  model["roads"] = {road_json()};
  const RunData run = read_run(write_run_dir("settings_road", model, box_columns(), {{0, 0, 0, 0, 1, 0, 0, 0}}));
  ASSERT_EQ(run.roads.size(), 1u);
  const Image road = render_as_cli(run, 0);
  ASSERT_TRUE(differ(bare, road));
  // The obstacles in their own colour (ochre: red well above blue), none of it without the road.
  auto ochre = [](const uint8_t* p) { return p[0] > 70 && p[0] > p[2] + 40 && p[1] > p[2] + 10 && p[0] < p[1] + 80; };
  EXPECT_EQ(count_pixels(bare, ochre), 0);
  EXPECT_GT(count_pixels(road, ochre), 150);
  // Real geometry: in the image column through the plateau (ξ = 1.2) and through the flat lane
  // (ξ = −0.6) the road's topmost pixel (the first that differs from the bare image, scanning
  // down) is its back edge η = 0.6 at the height the samples give, projected through the camera:
  // within 2 pixels (the back edge's silhouette against the ground behind it).
  Camera cam;
  cam.eye = Vec3(0, -3, 0.5);
  cam.target = Vec3::Zero();
  cam.up = Vec3::UnitZ();
  cam.fov = 40;
  const double aspect = double(road.width) / road.height;
  for (const auto& [x, h] : std::vector<std::pair<double, double>>{{1.2, 0.2}, {-0.6, 0.0}}) {
    const Eigen::Vector2d ndc = cam.project(Vec3(x, 0.6, -0.25 + h), aspect);
    const int column = int((ndc.x() + 1) / 2 * road.width), row = int((1 - ndc.y()) / 2 * road.height);
    int top = -1;
    for (int y = 0; y < road.height && top < 0; ++y)
      for (int k = 0; k < 3 && top < 0; ++k)
        if (std::abs(int(road.at(column, y)[k]) - int(bare.at(column, y)[k])) > 12) top = y;
    EXPECT_NEAR(top, row, 2) << "column " << column << " (xi = " << x << ")";
  }
}

}  // namespace
}  // namespace gimbal::render::test
