// The contract between the two stages (docs/run_directory.md): every shipped scene simulated for a
// few frames by the solver and read back by the renderer. The render settings the renderer reads
// must equal, field by field, what the scene reader made of the scene's render: block (one
// definition, common/render_settings.h), and every shape, joint type and force drawing the
// solver writes must be one the renderer knows. This is the test that catches a setting the
// solver validates and the renderer ignores, or a type only one stage knows.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include "render/draw_list.h"
#include "render/frames.h"
#include "render/run_reader.h"
#include "render/view.h"
#include "solver/cli/simulate_command.h"
#include "solver/constraints/joint_kinds.h"
#include "solver/model/visual.h"
#include "solver/spec/load_scene.h"
#include "tests/support/paths.h"

namespace gimbal::test {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

std::vector<fs::path> shipped_scenes() {
  std::vector<fs::path> out;
  for (const fs::path& dir : {scenes_dir(), scenes_dir() / "validation"})
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Every field, one by one, so that a failure names the setting that drifted.
void expect_same_settings(const RenderSettings& a, const RenderSettings& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.views, b.views);
  ASSERT_EQ(a.cameras.size(), b.cameras.size());
  for (const auto& [name, c] : a.cameras) {
    SCOPED_TRACE("camera " + name);
    ASSERT_TRUE(b.cameras.count(name));
    const CameraSetting& d = b.cameras.at(name);
    EXPECT_EQ(c.follow, d.follow);
    EXPECT_EQ(c.position, d.position);
    EXPECT_EQ(c.target, d.target);
    if (!c.follow.empty()) {
      EXPECT_EQ(c.offset, d.offset);
      EXPECT_EQ(c.target_offset, d.target_offset);
    }
    EXPECT_EQ(c.up, d.up);
    EXPECT_EQ(c.fov, d.fov);
    EXPECT_EQ(c.replaces_preset, d.replaces_preset);
  }
  EXPECT_EQ(a.magnify, b.magnify);
  EXPECT_EQ(a.background.text(), b.background.text());
  EXPECT_EQ(a.ground, b.ground);
  EXPECT_EQ(a.shadows, b.shadows);
  EXPECT_EQ(a.wireframe, b.wireframe);
  EXPECT_EQ(a.show_joints, b.show_joints);
  EXPECT_EQ(a.show_forces, b.show_forces);
  EXPECT_EQ(a.force_scale, b.force_scale);
  EXPECT_TRUE(a.trails == b.trails);
  EXPECT_TRUE(a.plots == b.plots);
  EXPECT_EQ(a.strip.count, b.strip.count);
  EXPECT_EQ(a.strip.times, b.strip.times);
  EXPECT_EQ(a.strip.view, b.strip.view);
  EXPECT_EQ(a.strip.rows, b.strip.rows);
  EXPECT_EQ(a.strip.columns, b.strip.columns);
  EXPECT_EQ(a.strip.caption, b.strip.caption);
  EXPECT_TRUE(a == b);   // and the whole, should a field be added above but not here
}

// What model.json says the renderer must draw: each shape, joint type and force drawing known.
void expect_known_types(const fs::path& model_file) {
  json m;
  std::ifstream(model_file) >> m;
  auto shapes = [&](const json& visuals) {
    for (const auto& v : visuals) {
      const std::string s = v.value("shape", "");
      EXPECT_NE(std::find(render::known_shapes().begin(), render::known_shapes().end(), s), render::known_shapes().end())
          << "shape " << s;
    }
  };
  for (const auto& b : m["bodies"]) shapes(b["visual"]);
  shapes(m["ground"]["visual"]);
  for (const auto& j : m["joints"])
    EXPECT_TRUE(render::joint_marker_for_type(j["type"].get<std::string>())) << "joint type " << j["type"];
  for (const auto& f : m["forces"]) {
    if (f.contains("draw")) EXPECT_TRUE(render::parse_force_draw(f["draw"].get<std::string>())) << f.dump();
    else EXPECT_TRUE(render::force_draw_for_type(f["type"].get<std::string>())) << "force type " << f["type"];
  }
}

TEST(RunContract, EveryShippedSceneReadsBackWithTheSameRenderSettings) {
  const auto scenes = shipped_scenes();
  ASSERT_GE(scenes.size(), 10u);
  for (const fs::path& scene : scenes) {
    SCOPED_TRACE(scene.string());
    const Model model = load_scene(scene.string());
    const fs::path run_dir = scratch_dir("contract_" + scene.stem().string());
    SimulateArgs args;
    args.scene = scene.string();
    args.out_dir = run_dir.string();
    args.end_time = 4.0 / model.simulation.frame_rate;   // five frames
    args.quiet = true;
    ASSERT_EQ(run_simulate(args), 0);
    const render::RunData run = render::read_run(run_dir);
    EXPECT_EQ(run.frames(), 5);
    expect_same_settings(model.render, run.render);
    // Every CSV column has its unit in model.json "columns" (the plots' axis labels).
    for (const render::Table* t : {&run.trajectory, run.outputs ? &*run.outputs : nullptr}) {
      if (!t) continue;
      for (const std::string& c : t->columns) EXPECT_TRUE(run.columns.count(c)) << "column " << c << " of " << t->file;
    }
    expect_known_types(run_dir / "model.json");
    // The renderer accepts every view the scene names (cameras and presets resolve).
    render::MeshLibrary meshes;
    const render::SceneBuilder builder(run, meshes, {});
    for (const std::string& v : run.render.views) EXPECT_NO_THROW(render::resolve_camera(v, builder, 0, 16.0 / 9)) << v;
    if (!run.render.strip.view.empty()) {
      EXPECT_NO_THROW(render::resolve_camera(run.render.strip.view, builder, 0, 16.0 / 9));
    }
  }
}

TEST(RunContract, EveryKindTheSolverHasIsKnownToTheRenderer) {
  for (const std::string& s : visual_shapes())
    EXPECT_NE(std::find(render::known_shapes().begin(), render::known_shapes().end(), s), render::known_shapes().end())
        << "shape " << s;
  for (const std::string& j : joint_kind_names()) EXPECT_TRUE(render::joint_marker_for_type(j)) << "joint kind " << j;
  // Every force type, written by the solver into model.json (until the force-kind table exists,
  // the types are those the scene reader accepts: solver/spec/load_scene.cc).
  const std::string scene = R"Y(format: gimbal-scene/1
bodies:
  - {name: a, mass: 1, inertia: [1, 1, 1], position: [0, 0, 1]}
  - {name: b, mass: 1, inertia: [1, 1, 1], position: [1, 0, 1]}
joints:
  - {name: hinge, type: revolute, body1: ground, body2: a, at: [0, 0, 1], axis: [0, 1, 0]}
forces:
  - {name: s, type: spring-damper, body1: a, point1: [0, 0, 0], body2: b, point2: [0, 0, 0], stiffness: 10}
  - {name: r, type: torsional-spring-damper, joint: hinge, stiffness: 1}
  - {name: f, type: force, body: b, force: [0, 0, 1]}
  - {name: q, type: torque, body: b, torque: [0, 0, 1]}
simulation: {end_time: 0.1, frame_rate: 30}
)Y";
  const fs::path dir = scratch_dir("contract_forces");
  std::ofstream(dir / "forces.yaml") << scene;
  SimulateArgs args;
  args.scene = (dir / "forces.yaml").string();
  args.out_dir = (dir / "run").string();
  args.quiet = true;
  ASSERT_EQ(run_simulate(args), 0);
  expect_known_types(dir / "run" / "model.json");
  const render::RunData run = render::read_run(dir / "run");
  ASSERT_EQ(run.forces.size(), 4u);
  EXPECT_EQ(run.forces[0].draw, render::ForceDraw::kHelix);   // the spring is a coil
  for (int k = 1; k < 4; ++k) EXPECT_EQ(run.forces[size_t(k)].draw, render::ForceDraw::kNone);
}

TEST(RunContract, OutputColumnsCarryTheirUnits) {
  const fs::path dir = scratch_dir("contract_units");
  SimulateArgs args;
  args.scene = (scenes_dir() / "pendulum.yaml").string();
  args.out_dir = (dir / "run").string();
  args.end_time = 0.1;
  args.quiet = true;
  ASSERT_EQ(run_simulate(args), 0);
  const render::RunData run = render::read_run(dir / "run");
  EXPECT_EQ(run.columns.at("t").unit, "s");
  EXPECT_EQ(run.columns.at("pivot.fx").unit, "N");
  EXPECT_EQ(run.columns.at("pivot.fx").quantity, "force");
  EXPECT_EQ(run.columns.at("pivot.tz").unit, "N m");
  EXPECT_EQ(run.columns.at("bob.x").unit, "m");
  EXPECT_EQ(run.columns.at("kinetic").unit, "J");
}

TEST(RunContract, UncolouredBodiesGetThePaletteColour) {
  // The solver used to write its default grey into every visual, so the renderer's palette for
  // uncoloured bodies never applied.
  const fs::path dir = scratch_dir("contract_palette");
  std::ofstream(dir / "s.yaml") << "format: gimbal-scene/1\nbodies:\n"
                                    "  - {name: a, mass: 1, inertia: [1, 1, 1], visual: [{box: {size: [1, 1, 1]}}]}\n"
                                    "  - {name: b, mass: 1, inertia: [1, 1, 1], visual: [{box: {size: [1, 1, 1]}, color: \"#ff0000\"}]}\n"
                                    "simulation: {end_time: 0.05}\n";
  SimulateArgs args;
  args.scene = (dir / "s.yaml").string();
  args.out_dir = (dir / "run").string();
  args.quiet = true;
  ASSERT_EQ(run_simulate(args), 0);
  const render::RunData run = render::read_run(dir / "run");
  EXPECT_FALSE(run.bodies[0].visuals[0].has_color);
  EXPECT_TRUE(run.bodies[1].visuals[0].has_color);
  render::MeshLibrary meshes;
  const render::SceneBuilder scene(run, meshes, {});
  render::FrameScene frame;
  scene.build(0, frame);
  ASSERT_EQ(frame.items.size(), 2u);
  EXPECT_EQ(frame.items[0].color, render::palette_color(0));   // blue, body 0's palette colour
  EXPECT_EQ(frame.items[1].color, glm::vec4(1, 0, 0, 1));
}

}  // namespace
}  // namespace gimbal::test
