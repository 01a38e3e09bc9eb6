// Every class of scene-file error is reported as `file:line:col: error: <what was expected>`, all
// of them in one pass. The tests pin the location and the message text.
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.h"
#include "solver/spec/load_scene.h"
#include "tests/support/scene_errors.h"

namespace gimbal {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

using test::errors_of;

// Lines 1..5 of most scenes below: one good body, so each test adds only what it breaks (line 6 on).
const std::string kBody = R"Y(format: gimbal-scene/1
bodies:
  - name: link1
    mass: 1
    inertia: [0.1, 0.1, 0.1]
)Y";

TEST(SceneErrors, UnknownKeyWithDidYouMean) {
  const std::string e = errors_of(kBody + "    dampnig: 3\n" + "gravty: [0, 0, -1]\n");
  EXPECT_THAT(e, HasSubstr("bad.yaml:6:5: error: body 'link1': unknown key 'dampnig'"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:7:1: error: scene: unknown key 'gravty' (did you mean 'gravity'?)"));
}

TEST(SceneErrors, DuplicateKeysAndNamesAndNoBodies) {
  const std::string e = errors_of(kBody + "    mass: 2\n  - {name: link1, mass: 1, inertia: [1, 1, 1]}\n");
  EXPECT_THAT(e, HasSubstr("bad.yaml:6:5: error: body 'link1': key 'mass' is given twice"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:7:12: error: body 'link1': the name is used twice"));
  EXPECT_THAT(errors_of("name: empty\n"), HasSubstr("bad.yaml:1:1: error: scene: needs at least one body"));
}

TEST(SceneErrors, WrongType) {
  const std::string e = errors_of(kBody + "    position: 3\n" + "simulation: {end_time: [1]}\n");
  EXPECT_THAT(e, HasSubstr("bad.yaml:6:15: error: body 'link1' position: expected a list of 3 numbers"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:7:24: error: simulation end_time: expected a number"));
}

TEST(SceneErrors, MissingRequiredKey) {
  const std::string e = errors_of("bodies:\n  - name: a\n    inertia: [1, 1, 1]\n");
  EXPECT_THAT(e, HasSubstr("bad.yaml:2:5: error: body 'a': missing required key 'mass'"));
}

TEST(SceneErrors, UnknownBodyWithDidYouMean) {
  const std::string e = errors_of(kBody + R"Y(joints:
  - name: pin
    type: revolute
    body1: ground
    body2: lnik1
    at: [0, 0, 0]
    axis: [0, 0, 1]
)Y");
  EXPECT_THAT(e, HasSubstr("bad.yaml:10:12: error: joint 'pin' body2: unknown body 'lnik1' (did you mean 'link1'?)"));
}

TEST(SceneErrors, UnknownJointType) {
  const std::string e = errors_of(kBody + "joints:\n  - {name: p, type: revolut, body1: ground, body2: link1, "
                                          "at: [0, 0, 0], axis: [0, 0, 1]}\n");
  EXPECT_THAT(e, HasSubstr("bad.yaml:7:21: error: joint 'p': type 'revolut' is not one of: spherical, revolute"));
  EXPECT_THAT(e, HasSubstr("(did you mean 'revolute'?)"));
}

TEST(SceneErrors, ZeroAxisAndMissingAxis) {
  const std::string e = errors_of(kBody + R"Y(joints:
  - {name: p, type: revolute, body1: ground, body2: link1, at: [0, 0, 0], axis: [0, 0, 0]}
  - {name: q, type: cylindrical, body1: ground, body2: link1, at: [0, 0, 0]}
  - {name: u, type: universal, body1: ground, body2: link1, at: [0, 0, 0], axis1: [1, 0, 0], axis2: [1, 1, 0]}
)Y");
  EXPECT_THAT(e, HasSubstr("bad.yaml:7:81: error: joint 'p' axis: axis [0, 0, 0] has zero length"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:8:5: error: joint 'q': missing required key 'axis'"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:9:101: error: joint 'u': axis1 and axis2 must be perpendicular"));
}

TEST(SceneErrors, NegativeMass) {
  const std::string e = errors_of("bodies:\n  - {name: a, mass: -2.5, inertia: [1, 1, 1]}\n");
  EXPECT_THAT(e, HasSubstr("bad.yaml:2:21: error: body 'a': mass must be > 0, got -2.5"));
  EXPECT_THAT(errors_of("bodies:\n  - {name: a, mass: 0, inertia: [1, 1, 1]}\n"),
              HasSubstr("bad.yaml:2:21: error: body 'a': mass must be > 0, got 0"));
}

TEST(SceneErrors, InertiaNotPositiveDefiniteOrNotPhysical) {
  const std::string e = errors_of(R"Y(bodies:
  - {name: a, mass: 1, inertia: [1, -1, 1]}
  - {name: b, mass: 1, inertia: [1, 1, 3]}
  - {name: c, mass: 1, inertia: {xx: 1, yy: 1, zz: 1, xy: 2}}
)Y");
  EXPECT_THAT(e, HasSubstr("bad.yaml:2:33: error: body 'a': inertia is not positive definite"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:3:33: error: body 'b': inertia violates the triangle inequality"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:4:33: error: body 'c': inertia is not positive definite"));
}

TEST(SceneErrors, BadYaml) {
  const std::string e = errors_of("bodies:\n  - name: a\n    mass: [1, 2\n");
  EXPECT_THAT(e, HasSubstr("bad.yaml:4:1: error: YAML syntax: "));
  const std::string tab = errors_of("bodies:\n  - {name: a, mass: 1}\n  foo: }\n");
  EXPECT_THAT(tab, HasSubstr("bad.yaml:3:"));
}

TEST(SceneErrors, BadExpression) {
  const std::string e = errors_of(kBody + R"Y(forces:
  - {name: s, type: spring-damper, body1: ground, point1: [0, 0, 1], body2: link1, point2: [0, 0, 0], stiffness: "2*(l"}
  - {name: m, type: torque, body: link1, torque: [0, 0, "3*theta"]}
  - {name: f, type: force, body: link1, force: [0, 0, "x(lnk1)"]}
)Y");
  EXPECT_THAT(e, HasSubstr("bad.yaml:7:114: error: force 's' stiffness: expression '2*(l': "));
  EXPECT_THAT(e, HasSubstr("available variables: pi, t, l, ldot"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:8:57: error: force 'm' torque: expression '3*theta': 'theta' is not available here"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:9:55: error: force 'f' force: expression 'x(lnk1)': x(lnk1): unknown body 'lnk1' (did you mean 'link1'?)"));
  // a load-time number may use parameters only
  EXPECT_THAT(errors_of("bodies:\n  - {name: a, mass: \"2*t\", inertia: [1, 1, 1]}\n"),
              HasSubstr("bad.yaml:2:21: error: body 'a' mass: expression '2*t': 't' is not available here"));
}

TEST(SceneErrors, UnknownSetParameter) {
  const std::string text = "parameters: {mass: 1}\nbodies:\n  - {name: a, mass: mass, inertia: [1, 1, 1]}\n";
  const std::string e = errors_of(text, {{"mas", 2}});
  EXPECT_THAT(e, HasSubstr("bad.yaml: error: --set mas=2: the scene has no parameter 'mas' (did you mean 'mass'?)"));
  EXPECT_EQ(errors_of(text, {{"mass", 2}}), "(no error)");
}

TEST(SceneErrors, FormatDegOnNonAngleDriveOnSphericalAndAllAtOnce) {
  const std::string e = errors_of(R"Y(format: gimbal-scene/2
bodies:
  - {name: a, mass: {deg: 3}, inertia: [1, 1, 1]}
  - {name: b, mass: 1, inertia: [1, 1, 1], visual: [{box: {size: [1, 1, 1]}, color: "#12"}]}
joints:
  - {name: s, type: spherical, body1: a, body2: b, at: [0, 0, 0], drive: "t"}
  - {name: s2, type: revolute, body1: a, body2: a, at: [0, 0, 0], axis: [0, 0, 1]}
)Y");
  EXPECT_THAT(e, HasSubstr("bad.yaml:1:9: error: format: expected 'gimbal-scene/1'"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:3:21: error: body 'a' mass: '{deg: ...}' is only allowed for angles"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:4:85: error: body 'b' visual 1 color: expected \"#rrggbb\""));
  EXPECT_THAT(e, HasSubstr("bad.yaml:6:74: error: joint 's': a spherical joint cannot be driven"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:7:49: error: joint 's2': body1 and body2 are the same body 'a'"));
}

TEST(SceneErrors, MissingMeshAndRenderKeys) {
  const std::string e = errors_of(kBody + R"Y(    visual: [{mesh: {file: no/such.obj}}]
render:
  views: [side]
  sizes: [1, 2]
  cameras: {c: {follow: lnk1}}
)Y");
  EXPECT_THAT(e, HasSubstr("bad.yaml:6:28: error: body 'link1' visual 1 mesh: mesh file 'no/such.obj' not found"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:9:3: error: render: unknown key 'sizes' (did you mean 'size'?)"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:10:25: error: render camera 'c' follow: unknown body 'lnk1'"));
  EXPECT_THAT(errors_of("render: {views: [sde], background: blue}"),
              HasSubstr("bad.yaml:1:18: error: render views: 'sde' is neither a camera of render.cameras nor a "
                        "preset (iso, side, front, top, side-ortho, front-ortho, top-ortho) (did you mean 'side'?)"));
  EXPECT_THAT(errors_of("render: {views: [sde], background: blue}"), HasSubstr("bad.yaml:1:36: error: render background"));
}

TEST(SceneErrors, ACameraMayNotShadowAPresetWithoutSayingSo) {
  EXPECT_THAT(errors_of("render: {cameras: {side: {position: [0, -3, 0]}}}"),
              HasSubstr("bad.yaml:1:20: error: render camera 'side': 'side' is the name of a preset view; rename the "
                        "camera, or say `replaces_preset: true` (the preset stays reachable as preset:side)"));
  EXPECT_THAT(errors_of("render: {cameras: {preset:x: {position: [0, -3, 0]}}}"), HasSubstr("may not start with \"preset:\""));
  EXPECT_EQ(errors_of(kBody + "render: {cameras: {side: {position: [0, -3, 0], replaces_preset: true}}, "
                              "views: [side, preset:side]}\n"),
            "(no error)");
}

TEST(SceneErrors, ReferencesToJointsAndOutputs) {
  const std::string e = errors_of(kBody + R"Y(forces:
  - {name: t, type: torsional-spring-damper, joint: pn, stiffness: 1}
outputs:
  - {reaction: pn}
  - {velocity: lnk1}
  - {name: q, value: "angle(pn)"}
)Y");
  EXPECT_THAT(e, HasSubstr("bad.yaml:7:53: error: force 't': unknown joint 'pn'"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:9:16: error: output 1: unknown joint 'pn'"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:10:16: error: output 2 velocity: unknown body 'lnk1' (did you mean 'link1'?)"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:11:22: error: output 'q' value: expression 'angle(pn)'"));
}


// Odd shapes in any place give located errors, never another exception or a crash.
TEST(SceneErrors, OddShapesAreReportedNotThrown) {
  const char* cases[] = {
      "3",
      "bodies: 3",
      "bodies: [3, [1], {name: [1]}]",
      "bodies:\n  - {name: a, mass: 1, inertia: 3, position: {x: 1}, points: [1], visual: 3}",
      "bodies:\n  - {name: a, mass: 1, inertia: [1, 1, 1], visual: [3, {box: 3}, {box: {size: 3}, color: 3}]}",
      "bodies:\n  - {name: a, mass: 1, inertia: [1, 1, 1], orientation: 3}\njoints: [3, {type: [1]}, {name: j, type: revolute, body1: [1], body2: a}]",
      "bodies:\n  - {name: a, mass: 1, inertia: [1, 1, 1]}\njoints:\n  - {name: j, type: revolute, body1: ground, body2: a, at: 3, axis: {x: 1}, drive: [1]}",
      "forces: [3, {type: 3}, {name: f, type: force, body: 3, force: 3}]",
      "parameters: 3\nsimulation: 3\noutputs: 3\nrender: 3\nground: 3\nstates: [3]",
      "render: {size: 3, views: 3, cameras: 3, trails: 3, plots: 3, strip: 3, ground: [1]}",
      "render: {cameras: {a: 3, b: {follow: [1]}}, trails: [3], plots: [3, {y: {a: 1}}]}",
      "outputs: [3, {reaction: [1]}, {velocity: {a: 1}}, {energy: 3}, {name: [1], value: [2]}, {foo: 1}]",
      "states: [{name: s, rate: [1]}]",
      "bodies:\n  - {name: a, mass: 1, inertia: {xx: [1], yy: 1}}",
  };
  for (const char* c : cases) {
    const std::string e = errors_of(c);
    EXPECT_THAT(e, HasSubstr("bad.yaml:")) << c;
    EXPECT_THAT(e, HasSubstr(": error: ")) << c;
  }
}

}  // namespace
}  // namespace gimbal
