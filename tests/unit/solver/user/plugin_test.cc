// Libraries of user elements loaded with dlopen from the scene's `library:` key
// (docs/user_elements.md): the example library in examples/user_elements gives the trajectory of
// the same element compiled into this test (to 1e-12) and of the same law written as a built-in
// spring-damper expression, its actuator with its own ODE
// state matches the closed form, and every way a library can fail is exit 2 naming the scene's
// file:line:col (missing, not loadable, no entry point, another interface version, refused
// declarations) or, at run time, exit 3 naming the element and the time with the frames kept.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "solver/cli/simulate_command.h"
#include "solver/integrate/simulate.h"
#include "solver/spec/load_scene.h"
#include "solver/user/registry.h"
#include "tests/support/paths.h"

// examples/user_elements/example_elements.cc is compiled into this test as well: its entry point,
// called here against the in-process registry, registers the same element types.
extern "C" int gimbal_register_elements(gimbal::user::Registry* registry, int host_api_version);

namespace gimbal {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kExample = GIMBAL_EXAMPLE_ELEMENTS;  // the libraries' paths in the build tree (CMake)
const fs::path kNoEntry = GIMBAL_TEST_NO_ENTRY_POINT;
const fs::path kOtherVersion = GIMBAL_TEST_OTHER_VERSION;
const fs::path kFaulty = GIMBAL_TEST_FAULTY_ELEMENTS;
const fs::path kBadDeclarations = GIMBAL_TEST_BAD_DECLARATIONS;

FrameRecorder run(const fs::path& scene) {
  const Model m = load_scene(scene.string());
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  EXPECT_TRUE(r.ok) << r.error;
  return rec;
}

fs::path write_scene(const fs::path& dir, const std::string& text) {
  const fs::path scene = dir / "scene.yaml";
  std::ofstream(scene) << text;
  return scene;
}

struct Cli {
  int code;
  std::string err;
};

Cli simulate_cli(const fs::path& scene) {
  SimulateArgs args;
  args.scene = scene.string();
  args.out_dir = (scene.parent_path() / "run").string();
  args.quiet = true;
  ::testing::internal::CaptureStderr();
  const int code = run_simulate(args);
  return {code, ::testing::internal::GetCapturedStderr()};
}

int count_lines(const fs::path& p) {
  std::ifstream f(p);
  int n = 0;
  for (std::string line; std::getline(f, line);) ++n;
  return n;
}

// GIMBAL_PLUGIN_PATH for one test.
struct PluginPath {
  explicit PluginPath(const std::string& v) { setenv("GIMBAL_PLUGIN_PATH", v.c_str(), 1); }
  ~PluginPath() { unsetenv("GIMBAL_PLUGIN_PATH"); }
};

// Two bodies hung from the ground and from each other by hardening springs, swinging in 3-D.
std::string hanging(const std::string& spring1, const std::string& spring2) {
  return R"Y(format: gimbal-scene/1
gravity: [0, 0, -9.81]
bodies:
  - {name: a, mass: 2.0, inertia: [0.1, 0.2, 0.25], position: [0.3, 0.0, -1.0], velocity: [0, 0.8, 0]}
  - {name: b, mass: 1.5, inertia: [0.3, 0.2, 0.15], position: [0.6, 0.2, -2.0], angular_velocity: [0.4, -0.2, 1.0]}
forces:
)Y" + spring1 + spring2 + "simulation: {end_time: 2, frame_rate: 20, tolerance: 1.0e-10}\n";
}

// The built-in spring-damper with the stiffness expression k + k₃ (ℓ − ℓ₀)² applies the tension
// k x + k₃ x³ + c ℓ̇, the example's hardening_spring law. The library is found next to the scene.
TEST(Plugins, ExampleHardeningSpringMatchesTheBuiltInExpression) {
  const std::string keys1 = "body1: ground, point1: [0, 0, 0], body2: a, point2: [0.05, 0, 0.1]";
  const std::string keys2 = "body1: a, point1: [0, 0.05, -0.1], body2: b, point2: [0.1, 0, 0.1]";
  const fs::path dir = test::scratch_dir("plugin_hardening");
  fs::copy_file(kExample, dir / kExample.filename());
  const auto user = [&](const std::string& name, const std::string& keys, const char* law) {
    return "  - {name: " + name + ", type: user, element: hardening_spring, library: " +
           kExample.filename().string() + ", parameters: {" + keys + ", " + law + "}}\n";
  };
  const FrameRecorder plugin = run(write_scene(dir, hanging(user("s1", keys1, "stiffness: 400, cubic: 2.0e4, damping: 3, free_length: 0.8"),
                                                            user("s2", keys2, "stiffness: 250, cubic: 1.0e4, damping: 1, free_length: 0.9"))));
  const auto builtin = [&](const std::string& name, const std::string& keys, const char* law) {
    return "  - {name: " + name + ", type: spring-damper, " + keys + ", " + law + "}\n";
  };
  const FrameRecorder expr = run(write_scene(
      dir, hanging(builtin("s1", keys1, "stiffness: \"400 + 2.0e4*(l - 0.8)^2\", damping: 3, free_length: 0.8"),
                   builtin("s2", keys2, "stiffness: \"250 + 1.0e4*(l - 0.9)^2\", damping: 1, free_length: 0.9"))));
  const FrameRecorder linear = run(write_scene(dir, hanging(builtin("s1", keys1, "stiffness: 400, damping: 3, free_length: 0.8"),
                                                            builtin("s2", keys2, "stiffness: 250, damping: 1, free_length: 0.9"))));
  ASSERT_EQ(plugin.frames.size(), 41u);
  ASSERT_EQ(expr.frames.size(), plugin.frames.size());
  double cubic_effect = 0;
  for (size_t k = 0; k < plugin.frames.size(); ++k) {
    // The same law in another order of floating-point operations: rounding amplified over 2 s,
    // far below the 1e-10 integration tolerance times the motion (metres, m/s).
    EXPECT_LT((plugin.frames[k].q - expr.frames[k].q).cwiseAbs().maxCoeff(), 1e-8) << plugin.frames[k].t;
    EXPECT_LT((plugin.frames[k].qd - expr.frames[k].qd).cwiseAbs().maxCoeff(), 1e-7) << plugin.frames[k].t;
    cubic_effect = std::max(cubic_effect, (plugin.frames[k].q - linear.frames[k].q).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(cubic_effect, 1e-2) << "the cubic term must change the motion";
}

// The library's elements and the same source compiled into this program (registered in process
// through the registry, found without `library:`) give the same trajectory: the loaded code is the
// compiled code, with nothing lost on the way through dlopen and the C entry point. Both the
// hardening spring and the lag actuator, with its own ODE state. Tolerance 1e-12 (m, m/s and N):
// the same operations in the same order.
TEST(Plugins, LoadedLibraryGivesTheTrajectoryOfTheSameElementCompiledIn) {
  static const bool registered = [] {
    const int version = gimbal_register_elements(&in_process_user_elements(), user::kApiVersion);
    EXPECT_EQ(version, user::kApiVersion);
    return true;
  }();
  ASSERT_TRUE(registered);
  const fs::path dir = test::scratch_dir("plugin_same_as_compiled");
  fs::copy_file(kExample, dir / kExample.filename());
  const auto scene = [&](const std::string& library) {
    const std::string lib = library.empty() ? "" : ", library: " + library;
    return hanging("  - {name: s1, type: user, element: hardening_spring" + lib +
                       ", parameters: {body1: ground, point1: [0, 0, 0], body2: a, point2: [0.05, 0, 0.1], "
                       "stiffness: 400, cubic: 2.0e4, damping: 3, free_length: 0.8}}\n",
                   "  - {name: s2, type: user, element: hardening_spring" + lib +
                       ", parameters: {body1: a, point1: [0, 0.05, -0.1], body2: b, point2: [0.1, 0, 0.1], "
                       "stiffness: 250, cubic: 1.0e4, damping: 1}}\n"
                       "  - {name: push, type: user, element: lag_actuator" + lib +
                       ", parameters: {body: b, direction: [1, 1, 0], command: \"5*sin(3*t)\", tau: 0.3}}\n");
  };
  const FrameRecorder loaded = run(write_scene(dir, scene(kExample.filename().string())));
  const FrameRecorder compiled = run(write_scene(dir, scene("")));
  ASSERT_EQ(loaded.frames.size(), 41u);
  ASSERT_EQ(compiled.frames.size(), loaded.frames.size());
  for (size_t k = 0; k < loaded.frames.size(); ++k) {
    const FrameData &a = loaded.frames[k], &b = compiled.frames[k];
    EXPECT_LT((a.q - b.q).cwiseAbs().maxCoeff(), 1e-12) << a.t;
    EXPECT_LT((a.qd - b.qd).cwiseAbs().maxCoeff(), 1e-12) << a.t;
    ASSERT_EQ(a.states.size(), 1);   // the actuator's force state
    EXPECT_LT(std::abs(a.states[0] - b.states[0]), 1e-12) << a.t;
  }
  EXPECT_GT(std::abs(loaded.frames.back().states[0]), 0.1) << "the actuator must act";
}

// A 1 kg cart free along x pushed by the example's lag_actuator (own state F, Ḟ = (F_c − F)/τ,
// F_c = 2 N, τ = 0.5 s, F(0) = 0): F = F_c (1 − e^{−t/τ}), x = F_c (t²/2 − τ t + τ² (1 − e^{−t/τ})).
// The library is found through GIMBAL_PLUGIN_PATH.
TEST(Plugins, ActuatorWithOwnStateMatchesItsClosedForm) {
  const fs::path dir = test::scratch_dir("plugin_lag");
  const PluginPath path("/nonexistent:" + kExample.parent_path().string());
  const FrameRecorder rec = run(write_scene(dir, R"Y(format: gimbal-scene/1
gravity: [0, 0, 0]
bodies:
  - {name: cart, mass: 1, inertia: [1, 1, 1]}
joints:
  - {name: rail, type: translational, body1: ground, body2: cart, at: [0, 0, 0], axis: [1, 0, 0]}
forces:
  - {name: act, type: user, element: lag_actuator, library: libgimbal_example_elements.so,
     parameters: {body: cart, direction: [2, 0, 0], frame: body, command: "2", tau: 0.5}}
outputs:
  - {name: F, value: "state(act.force)"}
simulation: {end_time: 2, frame_rate: 10, tolerance: 1.0e-10}
)Y"));
  ASSERT_EQ(rec.frames.size(), 21u);
  const double Fc = 2, tau = 0.5;
  for (const auto& f : rec.frames) {
    const double e = std::exp(-f.t / tau);
    ASSERT_EQ(f.states.size(), 1);
    EXPECT_NEAR(f.states[0], Fc * (1 - e), 1e-8) << f.t;  // rtol 1e-10 on O(1) values
    EXPECT_NEAR(f.outputs[0], f.states[0], 1e-15) << f.t;
    EXPECT_NEAR(f.q[0], Fc * (f.t * f.t / 2 - tau * f.t + tau * tau * (1 - e)), 1e-8) << f.t;
  }
}

// The example scene: a 40 kg block on a guide, on the hardening mount (k = 2e4 N/m, k₃ = 2e7 N/m³,
// c = 800 N s/m: ζ ≈ 0.34 at ω ≈ 30 rad/s, so 1 s is ten decay times), lifted from t = 1 s by the
// lag actuator (200 N, τ = 0.2 s). Static deflections: k x + k₃ x³ = F − m g, F = 0 at t = 1 s and
// F = 200 (1 − e^{−10}) N at t = 3 s (Newton on the cubic here).
TEST(Plugins, EngineMountExampleSettlesOnItsStaticDeflections) {
  const PluginPath path(kExample.parent_path().string());
  const FrameRecorder rec = run(test::source_dir() / "examples" / "user_elements" / "engine_mount.yaml");
  ASSERT_EQ(rec.frames.size(), 151u);
  const double m = 40, g = 9.81, k = 2.0e4, k3 = 2.0e7;
  const auto deflection = [&](double F) {
    double x = (F - m * g) / k;
    for (int it = 0; it < 50; ++it) x -= (k * x + k3 * x * x * x - (F - m * g)) / (k + 3 * k3 * x * x);
    return x;
  };
  const FrameData& before = rec.frames[50];
  const FrameData& after = rec.frames.back();
  ASSERT_NEAR(before.t, 1.0, 1e-12);
  const double F_end = 200 * (1 - std::exp(-2.0 / 0.2));
  EXPECT_NEAR(after.outputs[1], F_end, 1e-4);  // the actuator's state, rtol 1e-8 on 200 N
  EXPECT_NEAR(before.outputs[0], deflection(0), 1e-5);      // 1e-5 m of 16 mm: e^{-10} of the drop
  EXPECT_NEAR(after.outputs[0], deflection(F_end), 1e-5);   // the lifted block, 11 mm
  EXPECT_GT(std::abs(deflection(0) + m * g / k), 3e-3) << "the cubic term must matter";
}

// Lines 1..5: a body for the element of line 6 (its `library:` value at column 63).
std::string one_element(const std::string& library, const std::string& element = "hardening_spring") {
  return "format: gimbal-scene/1\nbodies:\n  - {name: a, mass: 1, inertia: [1, 1, 1]}\nforces:\n"
         "  # the element\n  - {name: e, type: user, element: " + element + ", library: " + library +
         ", parameters: {body1: ground, point1: [0, 0, 0], body2: a, point2: [0, 0, 0], stiffness: 1}}\n";
}

TEST(Plugins, LibraryThatCannotBeUsedIsExitTwoAtItsKey) {
  const fs::path dir = test::scratch_dir("plugin_errors");
  Cli c = simulate_cli(write_scene(dir, one_element("libnope.so")));
  EXPECT_EQ(c.code, 2);
  EXPECT_THAT(c.err, HasSubstr("scene.yaml:6:63: error: force 'e': library 'libnope.so' not found (looked for " +
                               (dir / "libnope.so").string()));
  std::ofstream(dir / "libtext.so") << "not a shared object\n";
  c = simulate_cli(write_scene(dir, one_element("libtext.so")));
  EXPECT_EQ(c.code, 2);
  EXPECT_THAT(c.err, HasSubstr("scene.yaml:6:63: error: force 'e': library '" + (dir / "libtext.so").string() +
                               "': cannot load the library: "));
  c = simulate_cli(write_scene(dir, one_element(kNoEntry.string())));
  EXPECT_EQ(c.code, 2);
  EXPECT_THAT(c.err, HasSubstr("has no entry point 'gimbal_register_elements'"));
  c = simulate_cli(write_scene(dir, one_element(kOtherVersion.string())));
  EXPECT_EQ(c.code, 2);
  EXPECT_THAT(c.err, HasSubstr("library '" + kOtherVersion.string() + "': the library was built against "
                               "user-element API version 999; this Gimbal has version 1: rebuild it"));
  c = simulate_cli(write_scene(dir, one_element(kBadDeclarations.string())));
  EXPECT_EQ(c.code, 2);
  EXPECT_THAT(c.err, HasSubstr("the library's declarations are refused: element 'twice' is registered twice; "
                               "element 'ranged' parameter 'tau': the default -1 must be > 0"));
  c = simulate_cli(write_scene(dir, one_element(kExample.string(), "hardening_sprign")));
  EXPECT_EQ(c.code, 2);
  EXPECT_THAT(c.err, HasSubstr("scene.yaml:6:36: error: force 'e': element 'hardening_sprign' is not registered by "
                               "library '" + kExample.string() + "' (did you mean 'hardening_spring'?)"));
}

// An exception thrown inside the library and a NaN rate stop the run: exit 3 naming the element,
// its scene location and the time, the frames up to then written.
TEST(Plugins, FailureInsideTheLibraryIsExitThreeNamingElementAndTime) {
  const fs::path dir = test::scratch_dir("plugin_failures");
  const std::string head = "format: gimbal-scene/1\ngravity: [0, 0, -9.81]\nbodies:\n"
                           "  - {name: a, mass: 1, inertia: [1, 1, 1]}\n";
  const std::string sim = "simulation: {end_time: 1, frame_rate: 10, max_step: 0.01}\n";
  Cli c = simulate_cli(write_scene(dir, head + "forces:\n  - {name: wheel, type: user, element: throws_after, library: " +
                                            kFaulty.string() + ", parameters: {body: a, after: 0.35}}\n" + sim));
  EXPECT_EQ(c.code, 3);
  EXPECT_THAT(c.err, HasSubstr("scene.yaml:6:5: user element 'wheel' (throws_after, " + kFaulty.string() +
                               "): loads() threw: the wheel left the road table at t = 0.3"));
  EXPECT_EQ(count_lines(dir / "run" / "trajectory.csv"), 1 + 4);  // header + t = 0 … 0.3
  c = simulate_cli(write_scene(dir, head + "states:\n  - {name: valve, element: nan_rate, library: " + kFaulty.string() +
                                            ", parameters: {after: 0.55}}\n" + sim));
  EXPECT_EQ(c.code, 3);
  EXPECT_THAT(c.err, HasSubstr("scene.yaml:6:5: user element 'valve' (nan_rate, " + kFaulty.string() +
                               "): rates() returned the non-finite rate "));
  EXPECT_THAT(c.err, HasSubstr("of state 'x' at t = 0.5"));
  EXPECT_EQ(count_lines(dir / "run" / "trajectory.csv"), 1 + 6);  // header + t = 0 … 0.5
  std::ifstream trajectory(dir / "run" / "trajectory.csv");
  std::string header;
  std::getline(trajectory, header);
  EXPECT_THAT(header, ::testing::EndsWith(",a.e3,valve.x"));  // the element's state, named as expressions name it
}

}  // namespace
}  // namespace gimbal
