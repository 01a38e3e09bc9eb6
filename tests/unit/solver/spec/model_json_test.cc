// model.json (docs/run_directory.md) from a loaded scene, and the mesh copies of the run directory.
#include "solver/io/model_json.h"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "solver/spec/load_scene.h"
#include "tests/support/paths.h"

namespace gimbal {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

TEST(EquivalentBox, ReproducesTheBoxItCameFrom) {
  // a uniform 1 x 2 x 3 box of 12 kg: J = m/12 (b²+c², a²+c², a²+b²) = (13, 10, 5)
  const Vec3 e = equivalent_box(12, Vec3(13, 10, 5).asDiagonal());
  EXPECT_NEAR((e - Vec3(1, 2, 3)).norm(), 0, 1e-14);
  // a point-like mass: clamped to 1e-3 of the largest extent, never zero
  const Vec3 p = equivalent_box(1, Vec3(1, 1, 2).asDiagonal());
  EXPECT_NEAR(p.z(), 1e-3 * p.maxCoeff(), 1e-15);
}

TEST(ModelJson, KeyFieldsAndMeshes) {
  const fs::path dir = test::scratch_dir("model_json");
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  std::ofstream(dir / "a" / "part.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";  // meshes that load
  std::ofstream(dir / "b" / "part.obj") << "v 1 1 1\nv 2 1 1\nv 1 2 1\nf 1 2 3\n";
  std::ofstream(dir / "s.yaml") << R"Y(
name: jtest
description: model.json test
gravity: [0, -9.81, 0]
bodies:
  - name: box
    mass: 12
    inertia: [13, 10, 5]
    position: [1, 0, 0]
    orientation: {axis: [0, 0, 1], angle: {deg: 90}}
    points: {tip: [0.5, 0, 0]}
    visual:
      - {box: {size: [1, 2, 3]}, color: "#ff0000"}
      - {mesh: {file: a/part.obj, scale: [1, 2, 3]}}
      - {mesh: {file: b/part.obj}}
      - {cylinder: {radius: 0.1, length: 2}}
joints:
  - {name: pin, type: revolute, body1: ground, body2: box, at: [0, 0, 0], axis: [0, 0, 1]}
forces:
  - {name: s, type: spring-damper, body1: ground, point1: [0, 1, 0], body2: box, point2: tip, stiffness: 1}
render: {views: [front]}
)Y";
  const Model m = load_scene((dir / "s.yaml").string());
  const json j = model_to_json(m);
  EXPECT_EQ(j["format"], "gimbal-model/1");
  EXPECT_EQ(j["name"], "jtest");
  EXPECT_EQ(j["description"], "model.json test");
  EXPECT_EQ(j["up"], json::array({0.0, 1.0, 0.0}));
  EXPECT_EQ(j["simulation"]["frame_rate"], 30.0);
  const json& b = j["bodies"][0];
  EXPECT_EQ(b["name"], "box");
  EXPECT_EQ(b["mass"], 12.0);
  EXPECT_EQ(b["inertia"][0], json::array({13.0, 0.0, 0.0}));
  EXPECT_NEAR(b["equivalent_box"][2].get<double>(), 3, 1e-14);
  EXPECT_EQ(b["points"]["tip"], json::array({0.5, 0.0, 0.0}));
  EXPECT_EQ(b["visual"][0]["shape"], "box");
  EXPECT_EQ(b["visual"][0]["size"], json::array({1.0, 2.0, 3.0}));
  EXPECT_EQ(b["visual"][0]["color"], json::array({1.0, 0.0, 0.0, 1.0}));
  EXPECT_EQ(b["visual"][0]["orientation"], json::array({1.0, 0.0, 0.0, 0.0}));
  EXPECT_EQ(b["visual"][1]["file"], "meshes/part.obj");
  EXPECT_EQ(b["visual"][1]["scale"], json::array({1.0, 2.0, 3.0}));
  EXPECT_EQ(b["visual"][2]["file"], "meshes/part-2.obj");  // same base name: made unique
  EXPECT_EQ(b["visual"][3]["length"], 2.0);
  EXPECT_EQ(b["visual"][3]["radius"], 0.1);
  EXPECT_EQ(j["ground"]["visual"], json::array());
  const json& pin = j["joints"][0];
  EXPECT_EQ(pin["body1"], "ground");
  EXPECT_EQ(pin["body2"], "box");
  EXPECT_EQ(pin["point1"], json::array({0.0, 0.0, 0.0}));
  // the pivot at the origin is at body x = -1 of the box (rotated 90° about z, CM at [1, 0, 0])
  EXPECT_NEAR(pin["point2"][1].get<double>(), 1.0, 1e-15);
  EXPECT_NEAR(pin["point2"][0].get<double>(), 0.0, 1e-15);
  EXPECT_NEAR(pin["axis2"][2].get<double>(), 1.0, 1e-15);
  const json& s = j["forces"][0];
  EXPECT_EQ(s["type"], "spring-damper");
  EXPECT_EQ(s["point2"], json::array({0.5, 0.0, 0.0}));
  EXPECT_EQ(j["flexible_bodies"], json::array());
  EXPECT_EQ(j["render"]["views"], json::array({"front"}));
  EXPECT_EQ(j["render"]["size"], json::array({1280, 720}));

  // the JSON reads back to the same values (17 significant digits are nlohmann's default)
  EXPECT_EQ(json::parse(j.dump()), j);

  const fs::path run = test::scratch_dir("model_json_run");
  copy_meshes(m, run);
  EXPECT_TRUE(fs::is_regular_file(run / "meshes" / "part.obj"));
  std::ifstream second(run / "meshes" / "part-2.obj");
  std::string line;
  std::getline(second, line);
  EXPECT_EQ(line, "v 1 1 1");
}

}  // namespace
}  // namespace gimbal
