// The battery every row of the force-kind table gets, run through the scene
// reader and the assembled system ([P84] eqs. 21-23; method.md §1.4, §6): each kind has an example
// element between two bodies in general poses; where the element has a potential, its generalized
// force at rest velocities is −∂V/∂q (central differences, compared on the tangent of |p| = 1,
// where the two may differ by a multiple of p); at its defining configuration and at rest a
// spring-like element applies nothing; the power gᵀq̇ of each example is what the element's own
// formula says; and model.json says how the renderer draws it.
#include <cmath>
#include <map>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/math/euler_params.h"
#include "solver/assemble/system.h"
#include "solver/forces/applied_load.h"
#include "solver/forces/force_kinds.h"
#include "solver/io/model_json.h"
#include "solver/solve/initial_assembly.h"
#include "solver/spec/load_scene.h"
#include "tests/support/user_test_elements.h"

namespace gimbal {
namespace {

// Two bodies in general poses (moving; b spins at about 1.5 rad/s relative to a about the hinge
// axis), a revolute joint between them at (0.6, 0.1, 0.2).
const char* kTwoBodies = R"Y(
gravity: [0, 0, 0]
bodies:
  - {name: a, mass: 2.0, inertia: [0.1, 0.2, 0.25], position: [0.3, -0.2, 0.5],
     orientation: {axis: [1, 2, 3], angle: 0.7}, velocity: [0.1, -0.3, 0.2], angular_velocity: [0.5, 0.1, -0.4]}
  - {name: b, mass: 1.5, inertia: [0.3, 0.2, 0.15], position: [1.0, 0.4, -0.3],
     orientation: {axis: [-1, 0.5, 2], angle: 1.9}, velocity: [-0.2, 0.1, 0.4], angular_velocity: [0.0, -0.3, 1.36]}
joints:
  - {name: hinge, type: revolute, body1: a, body2: b, at: [0.6, 0.1, 0.2], axis: [0.2, -0.6, 0.77]}
)Y";

// The joint is used only by elements that need one (the torsional element); the others get the
// bodies free (no joint), so that a displacement need not respect it.
struct Example {
  std::string forces;     // the `forces:` list
  bool needs_joint;       // keep the hinge (and displace about it)
  bool zero_at_rest;      // at the defining configuration and at rest the element applies nothing
  std::string extra = ""; // other top-level blocks the element needs (roads:)
};

const std::map<std::string, Example>& examples() {
  static const std::map<std::string, Example> ex = {
      {"spring-damper",
       {"  - {name: e, type: spring-damper, body1: a, point1: [0.1, 0.2, -0.1], body2: b, point2: [-0.2, 0.05, 0.1],"
        " stiffness: 300, damping: 25}\n", false, true}},
      {"torsional-spring-damper",
       {"  - {name: e, type: torsional-spring-damper, joint: hinge, stiffness: 40, damping: 3}\n", true, true}},
      {"force",
       {"  - {name: e, type: force, body: b, point: [0.3, -0.1, 0.2], frame: body, force: [3, -1, 2]}\n", false,
        false}},
      {"torque", {"  - {name: e, type: torque, body: b, frame: global, torque: [0.5, 0.7, -0.2]}\n", false, false}},
      // pure drag in still air of constant density: F = −½ ρ C_D S |v_P| v_P
      {"aerodynamic",
       {"  - {name: e, type: aerodynamic, body: b, point: [0.3, -0.1, 0.2], area: 2.0, density: 1.2,"
        " coefficients: {drag: 0.8}}\n", false, true}},
      {"joint-friction",
       {"  - {name: e, type: joint-friction, joint: hinge, mu: 0.3, pin_radius: 0.05, stiction_velocity: 1.0e-3}\n",
        true, true}},
      // the disc of b reaches 0.2 m into a flat road; radial spring only
      {"tire",
       {"  - {name: e, type: tire, wheel: b, axis: [0, 1, 0], radius: 0.5, road: floor, radial: {stiffness: 1.0e4}}\n",
        false, false, "roads:\n  - {name: floor, origin: [0, 0, -0.6]}\n"}},
      {"user",  // the spring-damper's law as a C++ user element (tests/support/user_test_elements.h)
       {"  - {name: e, type: user, element: test_spring, parameters: {body1: a, point1: [0.1, 0.2, -0.1], body2: b,"
        " point2: [-0.2, 0.05, 0.1], stiffness: 300, damping: 25}}\n", false, true}},
  };
  return ex;
}

Model example_model(const std::string& kind, const std::string& forces_override = "") {
  const Example& e = examples().at(kind);
  test::ensure_test_elements();
  std::string text = kTwoBodies;
  if (!e.needs_joint) text = text.substr(0, text.find("joints:"));
  text += e.extra + "forces:\n" + (forces_override.empty() ? e.forces : forces_override);
  return load_scene_from_string(text, "battery.yaml");
}

// g with the velocity-dependent (gyroscopic) part removed: evaluated at q̇ = 0.
VecX static_forces(MultibodySystem* sys, const VecX& q) {
  VecX g;
  sys->set_state(0, q, VecX::Zero(q.size()), VecX());
  sys->evaluate_forces(&g);
  return g;
}

// Moves body b away from the free state: a general displacement, or (hinge) a rotation by 0.3 rad
// about the joint axis through the joint point, which keeps the revolute joint assembled (the
// torsional element's θ is defined for a shared axis).
void displace(const Model& m, VecX* q, bool about_hinge) {
  if (!about_hinge) {
    q->segment<3>(7) += Vec3(0.1, -0.05, 0.08);
    q->segment<4>(10) = (q->segment<4>(10) + Vec4(0.02, 0.05, -0.03, 0.04)).normalized();
    return;
  }
  const Joint& j = m.joints[0];
  const Vec3 h = rotation_matrix(q->segment<4>(3)) * j.frame_i.C_local.col(2);
  const Vec3 P = q->segment<3>(0) + rotation_matrix(q->segment<4>(3)) * j.frame_i.s_local;
  const Mat3 R = rotation_matrix(from_axis_angle(h, 0.3));
  q->segment<3>(7) = P + R * (Vec3(q->segment<3>(7)) - P);
  q->segment<4>(10) = from_rotation_matrix(R * rotation_matrix(q->segment<4>(10)));
}

double power(MultibodySystem* sys, const VecX& q, const VecX& qd) {
  VecX g;
  sys->set_state(0, q, qd, VecX());
  sys->evaluate_forces(&g);
  return g.dot(qd);  // the gyroscopic term does no work: Ġ ṗ = 0
}

class ForceKindTest : public ::testing::TestWithParam<std::string> {};

TEST(ForceKinds, EveryKindHasAnExample) {
  for (const auto& name : force_kind_names()) EXPECT_TRUE(examples().count(name)) << name;
  EXPECT_EQ(find_force_kind("no-such-kind"), -1);
}

TEST_P(ForceKindTest, SceneReaderResolvesTheKind) {
  const Model m = example_model(GetParam());
  ASSERT_EQ(m.forces.size(), 1u);
  EXPECT_EQ(m.forces[0].type, GetParam());
  EXPECT_EQ(m.forces[0].kind, find_force_kind(GetParam()));
  ASSERT_TRUE(m.forces[0].params);
}

// The spring part of the generalized force is −∂V/∂q, where the element has a potential.
TEST_P(ForceKindTest, ConservativePartIsMinusGradientOfPotential) {
  const Model m = example_model(GetParam());
  MultibodySystem sys(m);
  VecX q, qd;
  initial_coordinates(m, &q, &qd);
  sys.set_state(0, q, VecX::Zero(q.size()), VecX());
  sys.initialize_references();
  displace(m, &q, examples().at(GetParam()).needs_joint);
  const VecX g = static_forces(&sys, q);
  const double V0 = sys.potential_energy();
  const double h = 1e-6;
  double largest = 0;
  for (int b = 0; b < 2; ++b) {
    const Vec4 p = q.segment<4>(7 * b + 3);
    const Mat4 T = Mat4::Identity() - p * p.transpose();  // tangent projector of |p| = 1
    Eigen::Matrix<double, 7, 1> grad;
    for (int c = 0; c < 7; ++c) {
      VecX qp = q, qm = q;
      qp[7 * b + c] += h;
      qm[7 * b + c] -= h;
      sys.set_state(0, qp, VecX::Zero(q.size()), VecX());
      const double Vp = sys.potential_energy();
      sys.set_state(0, qm, VecX::Zero(q.size()), VecX());
      grad[c] = (Vp - sys.potential_energy()) / (2 * h);
    }
    largest = std::max(largest, grad.norm());
    if (V0 == 0 && grad.norm() == 0) continue;  // no potential (applied loads): nothing to compare
    EXPECT_LT((g.segment<3>(7 * b) + grad.head<3>()).norm(), 1e-6) << "body " << b;
    EXPECT_LT((T * (g.segment<4>(7 * b + 3) + grad.tail<4>())).norm(), 1e-6) << "body " << b;
  }
  if (GetParam() == "spring-damper" || GetParam() == "torsional-spring-damper") {
    EXPECT_GT(largest, 1.0) << "the example must load the spring";
  }
}

TEST_P(ForceKindTest, AppliesNothingAtItsDefiningConfigurationAtRest) {
  if (!examples().at(GetParam()).zero_at_rest) GTEST_SKIP() << "an applied load acts at rest too";
  const Model m = example_model(GetParam());
  MultibodySystem sys(m);
  VecX q, qd;
  initial_coordinates(m, &q, &qd);
  sys.set_state(0, q, VecX::Zero(q.size()), VecX());
  sys.initialize_references();  // free length / angle: the one at t = 0
  const VecX g = static_forces(&sys, q);
  EXPECT_LT(g.cwiseAbs().maxCoeff(), 1e-12);
}

// Damping of the two spring-dampers dissipates c·rate², the applied loads deliver F·v_P + n·ω.
TEST_P(ForceKindTest, PowerMatchesTheElementsFormula) {
  const std::string& kind = GetParam();
  const Model m = example_model(kind);
  MultibodySystem sys(m);
  VecX q, qd;
  initial_coordinates(m, &q, &qd);
  sys.set_state(0, q, qd, VecX());
  sys.initialize_references();  // at the defining configuration: only damping and applied loads work
  double expected = 0;
  if (kind == "spring-damper") {
    const double ldot = sys.measure(MeasureKind::kSpringRate, 0);
    ASSERT_GT(std::abs(ldot), 0.05);
    expected = -25.0 * ldot * ldot;
  } else if (kind == "torsional-spring-damper") {
    // n h·(ω_i − ω_j) with n = c θ̇, θ̇ = h·(ω_j − ω_i): −c θ̇² when the axis is shared (it is here).
    const double rate = sys.measure(MeasureKind::kJointRate, 0);
    ASSERT_GT(std::abs(rate), 0.05);
    expected = -3.0 * rate * rate;
  } else if (kind == "aerodynamic") {
    // −½ ρ C_D S |v_P|³, v_P the velocity of the point (0.3, −0.1, 0.2) of b
    const Mat3 A = rotation_matrix(q.segment<4>(10));
    const Vec3 v_P = m.bodies[1].v0 + m.bodies[1].w0.cross(A * Vec3(0.3, -0.1, 0.2));
    expected = -0.5 * 1.2 * 0.8 * 2.0 * std::pow(v_P.norm(), 3);
  } else if (kind == "joint-friction") {
    // a reaction on the hinge (multipliers set by hand): τ = −μ R_p ‖F_⊥‖ sign θ̇ about h, power τ θ̇
    sys.evaluate_constraints(true, true);
    VecX lambda(sys.num_rows());
    for (int r = 0; r < lambda.size(); ++r) lambda[r] = 3.0 * std::sin(1.7 * r + 0.4);
    sys.set_last_lambda(lambda);
    const Vec3 F(sys.measure(MeasureKind::kJointFX, 0), sys.measure(MeasureKind::kJointFY, 0),
                 sys.measure(MeasureKind::kJointFZ, 0));
    const Vec3 h = rotation_matrix(q.segment<4>(3)) * m.joints[0].frame_i.C_local.col(2);
    const double rate = sys.measure(MeasureKind::kJointRate, 0);
    ASSERT_GT(std::abs(rate), 0.05);
    ASSERT_GT((F - F.dot(h) * h).norm(), 0.5);
    expected = -0.3 * 0.05 * (F - F.dot(h) * h).norm() * std::abs(rate);
  } else if (kind == "tire") {
    // F = k δ n at the contact point p (n the road's up, z): power F·(v + ω × (p − r))
    sys.set_state(0, q, qd, VecX());
    VecX g;
    sys.evaluate_forces(&g);
    const int f = 0;
    const auto quantity = [&](int k) { return sys.measure_of(MeasureRef{MeasureKind::kElement, f, k, -1}); };
    const double depth = quantity(0);
    ASSERT_GT(depth, 0.01);
    const Vec3 p(quantity(7), quantity(8), quantity(9));
    const Vec3 v_p = m.bodies[1].v0 + m.bodies[1].w0.cross(p - Vec3(q.segment<3>(7)));
    expected = 1.0e4 * depth * v_p.z();
    EXPECT_NEAR(p.z(), -0.6, 1e-9) << "the contact point lies on the road";
  } else if (kind == "user") {  // its law is the spring-damper example's: so is its power
    const Model builtin = example_model("spring-damper");
    MultibodySystem sys_builtin(builtin);
    sys_builtin.set_state(0, q, qd, VecX());
    sys_builtin.initialize_references();
    expected = power(&sys_builtin, q, qd);
    ASSERT_GT(std::abs(expected), 0.05);
  } else {
    const AppliedLoadParams& p = m.forces[0].as<AppliedLoadParams>();
    const Mat3 A = rotation_matrix(q.segment<4>(10));
    const Vec3 w = m.bodies[1].w0, v = m.bodies[1].v0;
    const Vec3 vec(p.vector[0].value, p.vector[1].value, p.vector[2].value);
    const Vec3 global = p.body_frame ? Vec3(A * vec) : vec;
    expected = kind == "force" ? global.dot(v + w.cross(A * p.point_local)) : global.dot(w);
  }
  EXPECT_NEAR(power(&sys, q, qd), expected, 1e-12 * std::max(1.0, std::abs(expected)));
}

TEST_P(ForceKindTest, ModelJsonSaysHowToDrawIt) {
  const Model m = example_model(GetParam());
  const nlohmann::json j = model_to_json(m);
  const auto& f = j["forces"][0];
  EXPECT_EQ(f["name"], "e");
  EXPECT_EQ(f["type"], GetParam());
  ASSERT_TRUE(f.contains("draw"));
  EXPECT_THAT(f["draw"].get<std::string>(), ::testing::AnyOf("helix", "line", "none"));
  if (f["draw"] != "none") {
    for (const char* key : {"body1", "point1", "body2", "point2"}) EXPECT_TRUE(f.contains(key)) << key;
  }
}

INSTANTIATE_TEST_SUITE_P(AllKinds, ForceKindTest, ::testing::ValuesIn(force_kind_names()),
                         [](const auto& info) {
                           std::string s = info.param;
                           for (char& c : s)
                             if (c == '-') c = '_';
                           return s;
                         });

// Both frames of an applied load (body and global axes) deliver F·v_P + n·ω.
TEST(AppliedLoads, ForceAndTorquePowerInBodyAndGlobalFrames) {
  for (const char* frame : {"global", "body"}) {
    const std::string forces = std::string("  - {name: f, type: force, body: b, point: [0.3, -0.1, 0.2], frame: ") +
                               frame + ", force: [3, -1, 2]}\n  - {name: t, type: torque, body: b, frame: " + frame +
                               ", torque: [0.5, 0.7, -0.2]}\n";
    const Model m = example_model("force", forces);
    MultibodySystem sys(m);
    VecX q, qd;
    initial_coordinates(m, &q, &qd);
    const bool body_frame = std::string(frame) == "body";
    const Mat3 A = rotation_matrix(q.segment<4>(10));
    const Vec3 w = m.bodies[1].w0, v = m.bodies[1].v0;
    const Vec3 F = body_frame ? Vec3(A * Vec3(3, -1, 2)) : Vec3(3, -1, 2);
    const Vec3 n = body_frame ? Vec3(A * Vec3(0.5, 0.7, -0.2)) : Vec3(0.5, 0.7, -0.2);
    const double expected = F.dot(v + w.cross(A * Vec3(0.3, -0.1, 0.2))) + n.dot(w);
    EXPECT_NEAR(power(&sys, q, qd), expected, 1e-12) << frame << " frame";
  }
}

}  // namespace
}  // namespace gimbal
