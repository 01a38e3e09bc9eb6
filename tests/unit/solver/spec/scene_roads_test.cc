// The scene's `roads:` (docs/scene_format.md, "Roads") and the scene keys of the new force kinds:
// roads reach the Model with their obstacles and model.json with a surface the renderer can draw
// (heights at the obstacles' crests and inside potholes as the formulas say, walls sampled on both
// sides); bad roads, road files and element keys are reported with file:line:col.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.h"
#include "solver/io/model_json.h"
#include "solver/spec/load_scene.h"
#include "tests/support/scene_errors.h"

namespace gimbal {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kBody = R"Y(bodies:
  - {name: wheel, mass: 5, inertia: [0.1, 0.2, 0.1], position: [0, 0, 0.3]}
)Y";

using test::errors_of;

// The height of road j's drawn surface at the sample nearest ξ (η = 0 row).
double drawn_height(const nlohmann::json& road, double xi) {
  const auto& s = road["surface"];
  const auto& xs = s["xi"];
  const auto& ys = s["eta"];
  size_t i = 0, j = 0;
  for (size_t k = 0; k < xs.size(); ++k)
    if (std::abs(xs[k].get<double>() - xi) < std::abs(xs[i].get<double>() - xi)) i = k;
  for (size_t k = 0; k < ys.size(); ++k)
    if (std::abs(ys[k].get<double>()) < std::abs(ys[j].get<double>())) j = k;
  return s["height"][i][j].get<double>();
}

TEST(SceneRoads, RunwayWithObstaclesReachesModelAndModelJson) {
  const Model m = load_scene_from_string(kBody + R"Y(roads:
  - name: runway
    profile: flat
    obstacles:
      - {type: bump, at: 40, height: 0.10, diameter: 0.6, lateral: [-0.5, 0.5]}
      - {type: pothole, at: 60, depth: 0.08, diameter: 0.4}
      - {type: ramp, at: 20, height: 1.0, length: 5.0, lateral: [0.2, 2.0]}
)Y", "runway.yaml");
  ASSERT_EQ(m.roads.size(), 1u);
  const auto& road = *m.roads[0].road;
  ASSERT_EQ(road.obstacles().size(), 3u);
  double h = 0;
  road.height(40.3, 0.0, &h, nullptr, nullptr);
  EXPECT_NEAR(h, 0.10, 1e-15);  // the bump's crest, (H/2)(1 − cos π)
  road.height(40.3, -0.7, &h, nullptr, nullptr);
  EXPECT_EQ(h, 0.0);            // outside its lane
  road.height(40.3, 0.7, &h, nullptr, nullptr);
  EXPECT_EQ(h, 1.0);            // on the ramp's plateau (it stays up: no top given)
  road.height(60.2, 3.0, &h, nullptr, nullptr);
  EXPECT_EQ(h, -0.08);          // in the pothole, across the whole road
  road.height(22.5, 1.0, &h, nullptr, nullptr);
  EXPECT_NEAR(h, 0.5, 1e-15);   // half-way up the ramp, under its track
  road.height(22.5, 0.0, &h, nullptr, nullptr);
  EXPECT_EQ(h, 0.0);            // beside it

  const nlohmann::json j = model_to_json(m)["roads"][0];
  EXPECT_EQ(j["name"], "runway");
  EXPECT_EQ(j["base"], "flat");
  ASSERT_EQ(j["obstacles"].size(), 3u);
  EXPECT_EQ(j["obstacles"][0]["type"], "bump");
  EXPECT_EQ(j["obstacles"][0]["height"], 0.10);
  EXPECT_EQ(j["obstacles"][0]["length"], 0.6);
  EXPECT_EQ(j["obstacles"][1]["type"], "pothole");
  EXPECT_EQ(j["obstacles"][1]["height"], 0.08);
  EXPECT_EQ(j["obstacles"][1]["shape"], "box");
  // the drawn extent covers the obstacles with 5 m either side; the surface shows each of them
  EXPECT_LE(j["along"][0].get<double>(), 15.0);
  EXPECT_GE(j["along"][1].get<double>(), 65.0);
  EXPECT_NEAR(drawn_height(j, 40.3), 0.10, 1e-3);
  EXPECT_NEAR(drawn_height(j, 60.2), -0.08, 1e-12);
  // both sides of the pothole's leading wall are samples: 0 just before, −depth just after
  const auto& xs = j["surface"]["xi"];
  int near_wall = 0;
  for (const auto& x : xs)
    if (std::abs(x.get<double>() - 60.0) < 1e-3) ++near_wall;
  EXPECT_GE(near_wall, 2);
  // up is −gravity (default gravity −z): the road's ζ axis is global z
  EXPECT_EQ(j["axes"][2], nlohmann::json({0.0, 0.0, 1.0}));
}

TEST(SceneRoads, ProfileFileAndItsErrorsAtTheFilesLine) {
  const fs::path dir = fs::temp_directory_path() / "gimbal_scene_roads";
  fs::create_directories(dir);
  std::ofstream(dir / "track.csv") << "x, z\n0, 0\n10, 0.5\n20, 0\n";
  std::ofstream(dir / "broken.csv") << "x, z\n0, 0\n10, oops\n";
  const std::string scene = kBody + "roads:\n  - {name: track, profile_file: track.csv}\n";
  std::ofstream(dir / "scene.yaml") << scene;
  const Model m = load_scene((dir / "scene.yaml").string());
  double h = 0;
  m.roads[0].road->height(5.0, 0.0, &h, nullptr, nullptr);
  EXPECT_NEAR(h, 0.25, 1e-15);  // linear between the rows
  EXPECT_EQ(model_to_json(m)["roads"][0]["base"], "profile");
  std::ofstream(dir / "scene2.yaml") << kBody + "roads:\n  - {name: track, profile_file: broken.csv}\n"
                                            "  - {name: gone, profile_file: missing.csv}\n";
  std::string e;
  try {
    load_scene((dir / "scene2.yaml").string());
  } catch (const InputError& err) {
    e = err.what();
  }
  EXPECT_THAT(e, HasSubstr("broken.csv:3:"));   // the bad field, at the file's own line
  EXPECT_THAT(e, HasSubstr("scene2.yaml:5:"));  // the missing file, where the scene names it
}

TEST(SceneRoads, BadRoadsAndElementKeysAreLocated) {
  const std::string e = errors_of(kBody + R"Y(roads:
  - name: r
    obstacles:
      - {type: bumpp, at: 1}
      - {type: bump, at: 1, diameter: 0.5}
      - {type: pothole, at: 2, depth: -0.1, diameter: 0.5}
forces:
  - {name: t, type: tire, wheel: wheel, axis: [0, 1, 0], radius: 0.3, road: rr, radial: {stiffness: 1e5}}
  - {name: a, type: aerodynamic, body: wheel, area: 1, coefficients: {drag: "0.5 + foo", pitch: 0.1}}
  - {name: s, type: spring-damper, body1: ground, point1: [0, 0, 0], body2: wheel, point2: [0, 0, 0],
     stiffness: 1, tension_only: maybe}
)Y");
  EXPECT_THAT(e, HasSubstr("bad.yaml:6:16: error: road 'r' obstacle 1: type 'bumpp' is not one of: bump, pothole, "
                           "ramp, step (did you mean 'bump'?)"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:7:9: error: road 'r' obstacle 2 (bump): missing required key 'height'"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:8:"));  // depth must be > 0
  EXPECT_THAT(e, HasSubstr("depth must be > 0"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:10:77: error: force 't': unknown road 'rr' (did you mean 'r'?)"));
  EXPECT_THAT(e, HasSubstr("moment coefficients (roll, pitch, yaw) need the reference length chord"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:11:77: error: force 'a' coefficients drag: expression '0.5 + foo'"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:13:34:"));  // tension_only: not a boolean
}

TEST(SceneRoads, JointFrictionAsAJointPropertyAndItsErrors) {
  const Model m = load_scene_from_string(kBody + R"Y(joints:
  - {name: axle, type: revolute, body1: ground, body2: wheel, at: [0, 0, 0.3], axis: [0, 1, 0],
     friction: {mu: [0.3, 0.2], pin_radius: 0.02, stribeck_velocity: 0.01}}
)Y", "j.yaml");
  ASSERT_EQ(m.forces.size(), 1u);
  EXPECT_EQ(m.forces[0].name, "axle");
  EXPECT_EQ(m.forces[0].type, "joint-friction");
  const std::string e = errors_of(kBody + R"Y(joints:
  - {name: ball, type: spherical, body1: ground, body2: wheel, at: [0, 0, 0.3], friction: {mu: 0.3}}
  - {name: axle, type: revolute, body1: ground, body2: wheel, at: [0, 0, 0.3], axis: [0, 1, 0],
     friction: {mu: 0.3, reaction_arm: 0.1}}
)Y");
  EXPECT_THAT(e, HasSubstr("joint 'ball' friction: joint 'ball' is spherical; joint friction needs a revolute, "
                           "translational or cylindrical joint"));
  EXPECT_THAT(e, HasSubstr("joint 'axle' friction: a revolute joint's friction needs pin_radius > 0 (m)"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:6:40: error: joint 'axle' friction: reaction_arm does not apply to a "
                           "revolute joint"));
}

}  // namespace
}  // namespace gimbal
