// C++ user elements compiled into the program (the in-process registry, docs/user_elements.md):
// a user force element integrates like the built-in kind with the same law, a user
// state-equation element matches its closed form, declarations and parameters are checked like
// built-in keys (file:line:col), and an element that fails at run time stops the run naming
// itself and the time.
#include <cmath>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.h"
#include "solver/integrate/simulate.h"
#include "solver/spec/load_scene.h"
#include "tests/support/scene_errors.h"
#include "tests/support/user_test_elements.h"

namespace gimbal {
namespace {

using ::testing::HasSubstr;

std::string errors_of(const std::string& text) {
  test::ensure_test_elements();
  return test::errors_of(text, {}, "user.yaml");
}

FrameRecorder run(const std::string& text, SimulationResult* result = nullptr) {
  test::ensure_test_elements();
  const Model m = load_scene_from_string(text, "user.yaml");
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  if (result) *result = r;
  else EXPECT_TRUE(r.ok) << r.error;
  return rec;
}

// Two bodies hung from the ground and from each other by springs, swinging in 3-D (gravity along
// −z, initial velocities out of plane): a general motion that loads both points of each spring.
std::string two_springs(const std::string& spring1, const std::string& spring2) {
  return R"Y(format: gimbal-scene/1
gravity: [0, 0, -9.81]
bodies:
  - {name: a, mass: 2.0, inertia: [0.1, 0.2, 0.25], position: [0.3, 0.0, -1.0], velocity: [0, 0.8, 0]}
  - {name: b, mass: 1.5, inertia: [0.3, 0.2, 0.15], position: [0.6, 0.2, -2.0], angular_velocity: [0.4, -0.2, 1.0]}
forces:
)Y" + spring1 + spring2 + "simulation: {end_time: 2, frame_rate: 20, tolerance: 1.0e-10}\n";
}

TEST(UserElements, ForceElementMatchesTheBuiltInSpringDamper) {
  const std::string keys1 = "body1: ground, point1: [0, 0, 0], body2: a, point2: [0.05, 0, 0.1]";
  const std::string keys2 = "body1: a, point1: [0, 0.05, -0.1], body2: b, point2: [0.1, 0, 0.1]";
  const FrameRecorder builtin =
      run(two_springs("  - {name: s1, type: spring-damper, " + keys1 + ", stiffness: 400, damping: 3, free_length: 0.8}\n",
                      "  - {name: s2, type: spring-damper, " + keys2 + ", stiffness: 250, damping: 1, free_length: 0.9}\n"));
  const FrameRecorder user = run(two_springs(
      "  - {name: s1, type: user, element: test_spring, parameters: {" + keys1 +
          ", stiffness: 400, damping: 3, free_length: 0.8}}\n",
      "  - {name: s2, type: user, element: test_spring, parameters: {" + keys2 +
          ", stiffness: 250, damping: 1, free_length: 0.9}}\n"));
  ASSERT_EQ(builtin.frames.size(), user.frames.size());
  ASSERT_EQ(user.frames.size(), 41u);
  double moved = 0;
  for (size_t k = 0; k < user.frames.size(); ++k) {
    moved = std::max(moved, (user.frames[k].q - user.frames[0].q).cwiseAbs().maxCoeff());
    // The same forces in another order of floating-point operations: the two runs differ by
    // rounding amplified over 2 s, far below the 1e-10 integration tolerance times the motion.
    EXPECT_LT((user.frames[k].q - builtin.frames[k].q).cwiseAbs().maxCoeff(), 1e-8) << user.frames[k].t;
    EXPECT_LT((user.frames[k].qd - builtin.frames[k].qd).cwiseAbs().maxCoeff(), 1e-7) << user.frames[k].t;
  }
  EXPECT_GT(moved, 0.1) << "the bodies must move";
}

// A cart free along x pushed by F = y, the output of a user lag ẏ = (u − y)/τ with u = 2 N,
// y(0) = 0: y = u (1 − e^{−t/τ}), and with m = 1 kg from rest x = u (t²/2 − τ t + τ² (1 − e^{−t/τ})).
TEST(UserElements, StateEquationElementMatchesItsClosedForm) {
  const FrameRecorder rec = run(R"Y(format: gimbal-scene/1
gravity: [0, 0, 0]
bodies:
  - {name: cart, mass: 1, inertia: [1, 1, 1]}
joints:
  - {name: rail, type: translational, body1: ground, body2: cart, at: [0, 0, 0], axis: [1, 0, 0]}
forces:
  - {name: push, type: force, body: cart, point: [0, 0, 0], frame: global, force: ["state(lag.y)", 0, 0]}
states:
  - {name: lag, element: test_lag, parameters: {input: "2", tau: 0.5}}
simulation: {end_time: 2, frame_rate: 10, tolerance: 1.0e-10}
)Y");
  ASSERT_EQ(rec.frames.size(), 21u);
  const double u = 2, tau = 0.5;
  for (const auto& f : rec.frames) {
    const double e = std::exp(-f.t / tau);
    ASSERT_EQ(f.states.size(), 1);
    EXPECT_NEAR(f.states[0], u * (1 - e), 1e-8) << f.t;  // rtol 1e-10 on O(1) values
    EXPECT_NEAR(f.q[0], u * (f.t * f.t / 2 - tau * f.t + tau * tau * (1 - e)), 1e-8) << f.t;
  }
}

TEST(UserElements, RegistryRefusesBadDeclarations) {
  UserRegistry r;
  using P = user::ParamSpec;
  user::add_element<test::TestLag>(r, "lag", user::Role::kStateEquation, "", {P::number("tau").positive()});
  user::add_element<test::TestLag>(r, "lag", user::Role::kStateEquation, "", {});
  user::add_element<test::TestLag>(r, "bad name", user::Role::kForce, "", {});
  user::add_element<test::TestLag>(r, "range", user::Role::kForce, "", {P::number("tau", -1.0).positive()});
  user::add_element<test::TestLag>(r, "point", user::Role::kForce, "", {P::point("p", "body")});
  user::add_element<test::TestLag>(r, "twice", user::Role::kForce, "", {P::number("k"), P::number("k")});
  user::add_element<test::TestLag>(r, "choice", user::Role::kForce, "", {P::string("m", "c").one_of("a|b")});
  EXPECT_EQ(r.names(), std::vector<std::string>{"lag"});
  ASSERT_EQ(r.problems().size(), 6u);
  EXPECT_THAT(r.problems()[0], HasSubstr("element 'lag' is registered twice"));
  EXPECT_THAT(r.problems()[1], HasSubstr("'bad name' is not a name"));
  EXPECT_THAT(r.problems()[2], HasSubstr("parameter 'tau': the default -1 must be > 0"));
  EXPECT_THAT(r.problems()[3], HasSubstr("on_body 'body' must name a body parameter declared before it"));
  EXPECT_THAT(r.problems()[4], HasSubstr("parameter 'k': declared twice"));
  EXPECT_THAT(r.problems()[5], HasSubstr("the default 'c' is not one of its choices"));
}

// Lines 1..6 of the error scenes: a body on which the elements below (line 8 on) act.
const std::string kHead = R"Y(format: gimbal-scene/1
bodies:
  - {name: a, mass: 1, inertia: [1, 1, 1]}
  - {name: b, mass: 1, inertia: [1, 1, 1], position: [1, 0, 0]}
joints: []
states: []
forces:
)Y";

TEST(UserElements, ParameterErrorsNameFileLineAndColumn) {
  const std::string e = errors_of(kHead + R"Y(  - {name: s, type: user, element: test_spring,
     parameters: {body1: a, point1: [0, 0, 0], body2: b, point2: [0, 0, 0], stifness: 3, free_length: -1}}
  - {name: f, type: user, element: test_sprung}
  - {name: g, type: user, element: test_failing, parameters: {body: a, after: 1, mode: boom}}
)Y");
  EXPECT_THAT(e, HasSubstr("user.yaml:9:77: error: force 's': unknown parameter 'stifness' of element "
                           "'test_spring' (did you mean 'stiffness'?)"));
  EXPECT_THAT(e, HasSubstr("user.yaml:9:18: error: force 's': missing required parameter 'stiffness' "
                           "(a number >= 0)"));
  EXPECT_THAT(e, HasSubstr("user.yaml:9:103: error: force 's' parameter 'free_length': must be >= 0, got -1"));
  EXPECT_THAT(e, HasSubstr("user.yaml:10:36: error: force 'f': element 'test_sprung' is not a user element "
                           "compiled into this program"));
  EXPECT_THAT(e, HasSubstr("did you mean 'test_spring'?"));
  EXPECT_THAT(e, HasSubstr("user.yaml:11:88: error: force 'g' parameter 'mode': expected one of nan, throw, "
                           "got 'boom'"));
}

TEST(UserElements, ConfigureErrorsAndRolesAreReportedAtTheElement) {
  const std::string e = errors_of(kHead + R"Y(  - {name: s, type: user, element: test_spring,
     parameters: {body1: a, point1: [0, 0, 0], body2: a, point2: [1, 0, 0], stiffness: 3, free_length: 1}}
  - {name: l, type: user, element: test_lag, parameters: {input: 1, tau: 1}}
)Y");
  EXPECT_THAT(e, HasSubstr("user.yaml:9:55: error: force 's' parameter 'body2': body1 and body2 are the same body"));
  EXPECT_THAT(e, HasSubstr("user.yaml:10:36: error: force 'l': element 'test_lag' is a state-equation element: "
                           "list it under states: with element: test_lag"));
  const std::string s = errors_of(kHead.substr(0, kHead.find("states:")) + R"Y(states:
  - {name: y, element: test_spring, parameters: {}}
  - {name: lag, element: test_lag, parameters: {input: "state(lag.x)", tau: 1}}
)Y");
  EXPECT_THAT(s, HasSubstr("user.yaml:7:24: error: state 'y': element 'test_spring' is a force element"));
  EXPECT_THAT(s, HasSubstr("user.yaml:8:56: error: state 'lag' parameter 'input': expression 'state(lag.x)': state(lag.x): unknown state "
                           "'lag.x' (did you mean 'lag.y'?)"));
}

// An element whose force turns NaN, or that throws, stops the run (exit 3 in the CLI) naming the
// element, where the scene declares it, and the time; the frames before stay.
TEST(UserElements, RunTimeFailureNamesTheElementAndTheTime) {
  for (const char* mode : {"nan", "throw"}) {
    SimulationResult r;
    const FrameRecorder rec = run(std::string(R"Y(format: gimbal-scene/1
gravity: [0, 0, -9.81]
bodies:
  - {name: a, mass: 1, inertia: [1, 1, 1]}
forces:
  - {name: bad, type: user, element: test_failing, parameters: {body: a, after: 0.55, mode: )Y") +
                                      mode + "}}\nsimulation: {end_time: 1, frame_rate: 10, max_step: 0.01}\n",
                                  &r);
    ASSERT_FALSE(r.ok) << mode;
    EXPECT_NEAR(r.failed_at, 0.56, 0.011) << mode;  // the first evaluation past 0.55 s (steps <= 0.01 s)
    EXPECT_THAT(r.error, HasSubstr("user.yaml:6:5: user element 'bad' (test_failing): loads() "));
    EXPECT_THAT(r.error, HasSubstr(std::string(mode) == "nan" ? "applied a non-finite force [nan, 0, 0] on body 'a'"
                                                              : "threw: the tire left its table"));
    EXPECT_THAT(r.error, HasSubstr(" at t = 0.5"));  // 0.55 … 0.56
    EXPECT_EQ(rec.frames.size(), 6u) << mode;  // t = 0 … 0.5
  }
}

}  // namespace
}  // namespace gimbal
