// Joints and force elements attached to flexible bodies (docs/method.md §7.5), checked through the
// assembled system at a state with non-zero modal coordinates and modal velocities, off the
// constraint manifold (Euler parameters not unit):
//   - for every joint kind of the table (and the driven revolute, cylindrical and translational),
//     with one or both bodies flexible, attached at a node and at an `at:` point between nodes:
//     the sparse Φ_q, modal columns included, against central differences of Φ; Φ_q q̇ − ν
//     against dΦ/dt and γ against −d²Φ/dt² along the trajectory q(τ) = q0 + q̇ τ, t = t0 + τ
//     (γ = Φ_q q̈ − Φ̈ with q̈ = 0 here; A(p) is the homogeneous form, so Φ is defined and
//     smooth for any p and the straight line needs no renormalization);
//   - spring-dampers, point forces and torques at flexible points, and a torsional spring at a
//     joint on a node: the generalized force's power Q·q̇ against the element's power computed
//     from the point kinematics r + A(p)(s̄ + Φ_P a) (F·v_P, −f ℓ̇, T·ω, −dV/dt).
// The scene: beam A (6 elements, 5 free-free modes) and Timoshenko beam B (6 elements, 4 modes)
// crossing at X, which is A's node 2 and lies between B's nodes 1 and 2; a rigid body R.
#include <cmath>
#include <random>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include "common/math/euler_params.h"
#include "solver/assemble/system.h"
#include "solver/constraints/joint_kinds.h"
#include "solver/flex/attachment.h"
#include "solver/model/attachment.h"
#include "solver/solve/initial_assembly.h"
#include "solver/spec/load_scene.h"

namespace gimbal {
namespace {

const Vec3 kDirA = Vec3(1.2, 0.3, 0.15);                   // A from the origin to kDirA
const Vec3 kX = kDirA / 3;                                  // A's node 2
const Vec3 kUB = Vec3(0.1, 0.9, -0.4).normalized();         // B's direction (1.2 m, 0.2 m elements)
const Vec3 kB0 = kX - 0.37 * kUB, kB1 = kX + 0.83 * kUB;    // X at 0.37 m: between B's nodes 1 and 2
const Vec3 kAMid = 0.55 * kDirA;                            // between A's nodes 3 and 4
const Vec3 kAxis = Vec3(0.2, -0.6, 0.77).normalized();
const Vec3 kAxis2 = kAxis.cross(Vec3(1, 0, 0)).normalized();  // ⟂ kAxis (universal)

std::string v3(const Vec3& v) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "[%.17g, %.17g, %.17g]", v.x(), v.y(), v.z());
  return buf;
}

std::string scene(const std::string& joints, const std::string& forces) {
  return "format: gimbal-scene/1\nname: flexible_attachments\ngravity: [0, 0, 0]\n"
         "bodies:\n"
         "  - {name: R, mass: 2, inertia: [0.1, 0.2, 0.25], position: [0.7, -0.3, 0.4],\n"
         "     orientation: {axis: [1, 2, 3], angle: 0.7}, points: {p: [0.1, 0.05, -0.1]}}\n"
         "flexible_bodies:\n"
         "  - name: A\n"
         "    beam: {nodes: [[0, 0, 0], " + v3(kDirA) + "], elements: 6, section: {rectangle: [0.03, 0.02], up: [0, 0, 1]},\n"
         "           material: {E: 2.1e11, G: 8.1e10, density: 7850}}\n"
         "    modes: 5\n"
         "    points: {n2: {node: 2}, mid: {at: " + v3(kAMid) + "}}\n"
         "  - name: B\n"
         "    beam: {nodes: [" + v3(kB0) + ", " + v3(kB1) + "], elements: 6, timoshenko: true,\n"
         "           section: {rectangle: [0.04, 0.03], up: [0, 0, 1]}, material: {E: 7.0e10, G: 2.6e10, density: 2700}}\n"
         "    modes: 4\n"
         "    points: {x: {at: " + v3(kX) + "}, n4: {node: 4}}\n" +
         (joints.empty() ? "" : "joints:\n" + joints) + (forces.empty() ? "" : "forces:\n" + forces);
}

// The attachments: 0 ground–A at A's node, 1 A (node)–R, 2 R–B (between B's nodes), 3 A (node)–B (between).
const char* const kBodies[4][2] = {{"ground", "A"}, {"A", "R"}, {"R", "B"}, {"A", "B"}};
// For the distance joint, the two (distinct) points.
const char* const kDistancePoints[4][2] = {
    {"[0.1, -0.5, 0.3]", "n2"}, {"n2", "p"}, {"p", "x"}, {"mid", "n4"}};

std::string joint_yaml(const std::string& kind, int config) {
  const std::string b1 = kBodies[config][0], b2 = kBodies[config][1];
  std::string type = kind, extra;
  if (kind.size() > 7 && kind.compare(kind.size() - 7, 7, "+driven") == 0) {
    type = kind.substr(0, kind.size() - 7);
    extra = type == "revolute" ? ", drive: \"0.3 * sin(2 * t)\"" : ", drive: \"0.1 * t^2 - 0.02 * t\"";
  }
  std::string j = "  - {name: j, type: " + type + ", body1: " + b1 + ", body2: " + b2;
  if (type == "distance")
    return j + ", point1: " + kDistancePoints[config][0] + ", point2: " + kDistancePoints[config][1] + "}\n";
  j += ", at: " + v3(kX);
  if (type == "universal") j += ", axis1: " + v3(kAxis) + ", axis2: " + v3(kAxis2);
  else j += ", axis: " + v3(kAxis);
  if (type == "screw") j += ", pitch: 0.05";
  return j + extra + "}\n";
}

// A state with every body's pose moved (|p| ≠ 1 unless unit_p), the modal coordinates at a few
// centimetres of deflection, and random velocities (ṗ = ½ Eᵀω, tangent to |p| = 1, if unit_p).
void perturbed_state(const MultibodySystem& sys, unsigned seed, bool unit_p, VecX* q, VecX* qd) {
  VecX qd0;
  initial_coordinates(sys.model(), q, &qd0);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  auto rnd = [&](int n) { VecX v(n); for (int i = 0; i < n; ++i) v[i] = u(rng); return v; };
  *qd = VecX::Zero(q->size());
  const CoordinateLayout& L = sys.coordinates();
  for (int b = 0; b < L.num_bodies(); ++b) {
    const BodyBlock& k = L.body(b);
    q->segment<3>(k.r()) += 0.02 * rnd(3);
    q->segment<4>(k.p()) += 0.03 * rnd(4);
    if (unit_p) q->segment<4>(k.p()).normalize();
    q->segment(k.modal(), k.num_modes) = 0.05 * rnd(k.num_modes);  // 1-4 cm at the nodes
    qd->segment<3>(k.r()) = rnd(3);
    qd->segment<4>(k.p()) = unit_p ? VecX(0.5 * E_matrix(q->segment<4>(k.p())).transpose() * rnd(3)) : VecX(0.7 * rnd(4));
    qd->segment(k.modal(), k.num_modes) = 2.0 * rnd(k.num_modes);
  }
}

class FlexibleJointTest : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(FlexibleJointTest, JacobianNuAndGammaMatchDerivativesOfPhi) {
  const std::string kind = std::get<0>(GetParam());
  const int config = std::get<1>(GetParam());
  const Model m = load_scene_from_string(scene(joint_yaml(kind, config), ""), "flexible_attachments.yaml");
  MultibodySystem sys(m);
  // the joint's rows (6 − dof, + 1 when driven) and the three bodies' normalization rows
  const std::string type = kind.substr(0, kind.find('+'));
  int joint_rows = kind.find('+') != std::string::npos ? 1 : 0;
  for (const auto& p : joint_kinds().at(find_joint_kind(type)).primitives) joint_rows += p.rows();
  ASSERT_EQ(sys.num_rows(), joint_rows + 3);
  VecX q, qd;
  perturbed_state(sys, 11 + static_cast<unsigned>(config), false, &q, &qd);
  const double t0 = 0.3;
  sys.set_state(t0, q, qd, VecX());
  sys.initialize_references();
  sys.evaluate_constraints(true, true);
  const MatX J = MatX(sys.Phi_q());
  const VecX nu = sys.nu(), gamma = sys.gamma();
  auto Phi_at = [&](const VecX& qq, double t) {
    sys.set_state(t, qq, qd, VecX());
    sys.evaluate_constraints(false, false);
    return VecX(sys.Phi());
  };
  // Φ_q against central differences (h = 1e-6: truncation ~1e-12, rounding ~1e-10).
  const double h = 1e-6;
  double worst_J = 0;
  for (int c = 0; c < q.size(); ++c) {
    VecX qp = q, qm = q;
    qp[c] += h;
    qm[c] -= h;
    const VecX fd = (Phi_at(qp, t0) - Phi_at(qm, t0)) / (2 * h);
    worst_J = std::max(worst_J, (J.col(c) - fd).cwiseAbs().maxCoeff());
    EXPECT_LT((J.col(c) - fd).cwiseAbs().maxCoeff(), 1e-7) << "column " << c;
  }
  // The modal columns are really there: the joint's rows move with the flexible bodies' modes.
  double modal_max = 0;
  for (int b = 0; b < sys.coordinates().num_bodies(); ++b) {
    const BodyBlock& k = sys.coordinates().body(b);
    const bool attached = m.bodies[static_cast<size_t>(b)].name == kBodies[config][0] ||
                          m.bodies[static_cast<size_t>(b)].name == kBodies[config][1];
    if (k.num_modes > 0 && attached)
      modal_max = std::max(modal_max, J.middleCols(k.modal(), k.num_modes).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(modal_max, 0.05);
  // Along q(τ) = q + q̇ τ, t = t0 + τ: five-point first and second derivatives (H = 1e-3; Φ is a
  // polynomial of degree ≤ 6 in τ for the non-driven kinds, so the truncation is ~1e-12 and the
  // rounding ~1e-9 for Φ̈).
  const double H = 1e-3;
  VecX P[5];
  for (int s = -2; s <= 2; ++s) P[s + 2] = Phi_at(q + s * H * qd, t0 + s * H);
  const VecX Phi_dot = (8 * (P[3] - P[1]) - (P[4] - P[0])) / (12 * H);
  const VecX Phi_ddot = (16 * (P[3] + P[1]) - (P[4] + P[0]) - 30 * P[2]) / (12 * H * H);
  const VecX v_err = J * qd - nu - Phi_dot, g_err = gamma + Phi_ddot;
  const double g_scale = 1 + gamma.cwiseAbs().maxCoeff();
  EXPECT_LT(v_err.cwiseAbs().maxCoeff(), 1e-8 * (1 + nu.cwiseAbs().maxCoeff() + (J * qd).cwiseAbs().maxCoeff()));
  EXPECT_LT(g_err.cwiseAbs().maxCoeff(), 1e-6 * g_scale) << "γ " << gamma.transpose() << "\n−Φ̈ " << -Phi_ddot.transpose();
  std::printf("%-22s config %d: |ΔΦ_q| %.1e, |Δν| %.1e, |Δγ|/(1+|γ|) %.1e (|γ| %.2g, modal |Φ_a| %.2g)\n",
              kind.c_str(), config, worst_J, v_err.cwiseAbs().maxCoeff(), g_err.cwiseAbs().maxCoeff() / g_scale,
              gamma.cwiseAbs().maxCoeff(), modal_max);
}

std::vector<std::string> kinds_and_drives() {
  std::vector<std::string> k = joint_kind_names();
  for (const char* d : {"revolute+driven", "cylindrical+driven", "translational+driven"}) k.push_back(d);
  return k;
}

std::string case_name(const ::testing::TestParamInfo<std::tuple<std::string, int>>& info) {
  static const char* const kConfig[4] = {"ground_Anode", "Anode_R", "R_Bbetween", "Anode_Bbetween"};
  std::string n = std::get<0>(info.param);
  for (char& c : n)
    if (c == '+') c = '_';
  return n + "_" + kConfig[std::get<1>(info.param)];
}

INSTANTIATE_TEST_SUITE_P(AllKinds, FlexibleJointTest,
                         ::testing::Combine(::testing::ValuesIn(kinds_and_drives()), ::testing::Range(0, 4)), case_name);

// ---- generalized forces of elements at flexible points, by virtual power ----

// The global position of body point `point` (a point name of the body, or its CM) at q:
// r + A(p)(s̄ + Φ_P a), with Φ_P the attachment's interpolated rows.
Vec3 point_at(const Model& m, const CoordinateLayout& L, int b, const Vec3& s_local, const VecX& q) {
  if (b < 0) return s_local;
  const Body& body = m.bodies[static_cast<size_t>(b)];
  const BodyBlock& k = L.body(b);
  Vec3 s = s_local;
  if (body.flexible) {
    const flex::AttachmentRows rows = flex::point_rows(*body.flexible, s_local, attachment_tolerance(body), SourceLoc());
    s += rows.Phi * q.segment(k.modal(), k.num_modes);
  }
  return q.segment<3>(k.r()) + rotation_matrix(Vec4(q.segment<4>(k.p()))) * s;
}

Vec3 named_point(const Model& m, int b, const std::string& name) {
  for (const auto& [n, s] : m.bodies[static_cast<size_t>(b)].points_local)
    if (n == name) return s;
  ADD_FAILURE() << "no point " << name;
  return Vec3::Zero();
}

// Five-point derivative of a vector function of τ at 0.
template <class F>
auto d_dtau(F f, double H) {
  return ((8 * (f(H) - f(-H)) - (f(2 * H) - f(-2 * H))) / (12 * H)).eval();
}

struct ForceCase {
  std::string name, joints, forces;
};

class FlexibleForcePower : public ::testing::Test {
 protected:
  // The element's generalized force at a flexible-body state: g with the element less g without.
  // on_joint: the state keeps the revolute joint of the torsional case aligned (its gradient is
  // the spring's torque only where h_i = h_j): the assembled poses, A's modal coordinates in the
  // null space of node 2's rotation rows Ψ₂ (its node still moves: Φ₂ a ≠ 0), random velocities.
  void setup(const ForceCase& c, bool on_joint = false) {
    with_ = load_scene_from_string(scene(c.joints, c.forces), "with.yaml");
    without_ = load_scene_from_string(scene(c.joints, ""), "without.yaml");
    MultibodySystem sf(with_), s0(without_);
    perturbed_state(sf, 5, true, &q_, &qd_);
    if (on_joint) {
      VecX qd0;
      const VecX q_moved = q_;
      initial_coordinates(with_, &q_, &qd0);
      const int A = with_.body_index("A");
      const BodyBlock& k = sf.coordinates().body(A);
      const MatX Psi2 = with_.bodies[static_cast<size_t>(A)].flexible->Psi_node(2);
      const MatX null = Eigen::FullPivLU<MatX>(Psi2).kernel();  // 5 modes, 3 rows: 2 columns
      q_.segment(k.modal(), k.num_modes) = 0.05 * null * Eigen::Vector2d(1, -0.7) / null.cwiseAbs().maxCoeff();
      const int B = with_.body_index("B");
      q_.segment(sf.coordinates().body(B).modal(), 4) = q_moved.segment(sf.coordinates().body(B).modal(), 4);
      for (int b = 0; b < sf.coordinates().num_bodies(); ++b) {  // ṗ tangent at the unmoved p
        const BodyBlock& kb = sf.coordinates().body(b);
        qd_.segment<4>(kb.p()) = 0.5 * E_matrix(q_.segment<4>(kb.p())).transpose() * Vec3(0.4 * b - 0.3, 0.8, -0.5 + b);
      }
    }
    VecX gf, g0;
    for (MultibodySystem* s : {&sf, &s0}) {
      s->set_state(0, q_, qd_, VecX());
      s->initialize_references();
    }
    sf.evaluate_forces(&gf);
    s0.evaluate_forces(&g0);
    Q_ = gf - g0;
    // the first joint's relative angle θ along q(τ) (for the torsional case)
    for (int s = -2; s <= 2; ++s) {
      sf.set_state(0, q_ + s * kH * qd_, qd_, VecX());
      theta_[s + 2] = with_.joints.empty() ? 0.0 : sf.measure(MeasureKind::kJointAngle, 0);
    }
    layout_ = CoordinateLayout(with_);
  }
  Vec3 point_along(int b, const Vec3& s, double tau) const { return point_at(with_, layout_, b, s, q_ + tau * qd_); }
  double power() const { return Q_.dot(qd_); }
  void expect_power(double expected, const std::string& what) const {
    const double scale = std::abs(expected) + 1e-3 * Q_.cwiseAbs().maxCoeff() * qd_.cwiseAbs().maxCoeff();
    EXPECT_NEAR(power(), expected, 1e-9 * scale) << what;
    EXPECT_GT(Q_.cwiseAbs().maxCoeff(), 0.1) << what;
    std::printf("%-26s Q·q̇ = %.12g, element power %.12g (relative difference %.1e)\n", what.c_str(), power(), expected,
                std::abs(power() - expected) / std::abs(expected));
  }
  // |Q| in the modal columns of body b (the load reaches the modes).
  double modal_load(int b) const { return Q_.segment(layout_.body(b).modal(), layout_.body(b).num_modes).cwiseAbs().maxCoeff(); }

  static constexpr double kH = 1e-4;
  Model with_, without_;
  CoordinateLayout layout_;
  VecX q_, qd_, Q_;
  double theta_[5] = {0, 0, 0, 0, 0};
};

TEST_F(FlexibleForcePower, SpringDamperBetweenFlexiblePoints) {
  // A (between nodes 3 and 4) to B (node 4); then ground to B (between nodes 1 and 2).
  const double k = 800, c = 15, l0 = 0.3;
  for (int variant = 0; variant < 2; ++variant) {
    const std::string f = variant == 0 ? "  - {name: s, type: spring-damper, body1: A, point1: mid, body2: B, point2: n4, stiffness: 800, damping: 15, free_length: 0.3}\n"
                                       : "  - {name: s, type: spring-damper, body1: ground, point1: [0.2, -0.4, 0.5], body2: B, point2: x, stiffness: 800, damping: 15, free_length: 0.3}\n";
    setup({"spring", "", f});
    const int A = with_.body_index("A"), B = with_.body_index("B");
    const int bi = variant == 0 ? A : kGround;
    const Vec3 si = variant == 0 ? named_point(with_, A, "mid") : Vec3(0.2, -0.4, 0.5);
    const Vec3 sj = named_point(with_, B, variant == 0 ? "n4" : "x");
    auto len = [&](double tau) { return Eigen::Matrix<double, 1, 1>((point_along(B, sj, tau) - point_along(bi, si, tau)).norm()); };
    const double l = len(0)[0], ldot = d_dtau(len, kH)[0];
    const double f_t = k * (l - l0) + c * ldot;  // tension, pulls the points together
    expect_power(-f_t * ldot, variant == 0 ? "spring A(mid)-B(n4)" : "spring ground-B(x)");
    EXPECT_GT(modal_load(B), 0.1);
    if (variant == 0) {
      EXPECT_GT(modal_load(A), 0.1);
    }
  }
}

TEST_F(FlexibleForcePower, PointForcesAtNodeAndBetweenNodes) {
  for (int variant = 0; variant < 2; ++variant) {
    const std::string f = variant == 0 ? "  - {name: F, type: force, body: A, point: n2, force: [3, -2, 5]}\n"
                                       : "  - {name: F, type: force, body: B, point: x, frame: body, force: [-1, 4, 2]}\n";
    setup({"force", "", f});
    const int b = with_.body_index(variant == 0 ? "A" : "B");
    const Vec3 s = named_point(with_, b, variant == 0 ? "n2" : "x");
    const Vec3 F = variant == 0 ? Vec3(3, -2, 5) : Vec3(rotation_matrix(Vec4(q_.segment<4>(layout_.body(b).p()))) * Vec3(-1, 4, 2));
    const Vec3 v = d_dtau([&](double tau) { return point_along(b, s, tau); }, kH);
    expect_power(F.dot(v), variant == 0 ? "force on A at node 2" : "body-frame force on B between nodes");
    EXPECT_GT(modal_load(b), 0.1);
  }
}

TEST_F(FlexibleForcePower, TorqueOnTheFloatingFrame) {
  // A torque on a flexible body (no point) turns its floating frame: power T·ω, ω = 2Eṗ.
  setup({"torque", "", "  - {name: T, type: torque, body: A, frame: body, torque: [0.5, -0.3, 0.8]}\n"});
  const BodyBlock& k = layout_.body(with_.body_index("A"));
  const Vec4 p = q_.segment<4>(k.p());
  const Vec3 T = rotation_matrix(p) * Vec3(0.5, -0.3, 0.8);
  expect_power(T.dot(2 * E_matrix(p) * qd_.segment<4>(k.p())), "body-frame torque on A");
}

TEST_F(FlexibleForcePower, TorsionalSpringAtAJointOnANode) {
  // A revolute joint between A's node 2 and R with a torsional spring (no damping): its
  // generalized force is minus the gradient of its potential ½k(θ − θ₀)², θ the relative angle of
  // the joint frames, A's frame turned by the node's small rotation: Q·q̇ = −dV/dτ. (Before the
  // couple reached the node's modal rows this failed by 160 %: the modal load was 0.)
  setup({"torsional", "  - {name: j, type: revolute, body1: A, body2: R, at: " + v3(kX) + ", axis: " + v3(kAxis) + "}\n",
         "  - {name: ts, type: torsional-spring-damper, joint: j, stiffness: 20, damping: 0, free_angle: 0.1}\n"},
        /*on_joint=*/true);
  // V = ½k(θ − θ₀)², θ the joint's relative angle (the system's measure, the element's θ)
  const double theta_dot = (8 * (theta_[3] - theta_[1]) - (theta_[4] - theta_[0])) / (12 * kH);
  const double dV = 20 * (theta_[2] - 0.1) * theta_dot;
  EXPECT_GT(std::abs(theta_dot), 0.1);
  expect_power(-dV, "torsional spring at A node 2");
  EXPECT_GT(modal_load(with_.body_index("A")), 0.01);
}

}  // namespace
}  // namespace gimbal

namespace gimbal {
namespace {

// The assembled mass matrix of the flexible bodies (M_q = Lᵀ𝕄L written by blocks,
// solver/assemble/flexible_inertia.cc) against the kinetic energy ½ wᵀ𝕄w, w = L q̇, computed
// through the other path (assemble_body_mass): ½ q̇ᵀ M q̇ = T for velocities of every kind, at
// non-zero modal coordinates. Evaluating the forces in between (the cached terms) changes nothing.
TEST(FlexibleInertiaAssembly, MassMatrixGivesTheKineticEnergy) {
  const Model m = load_scene_from_string(scene("", ""), "flexible_attachments.yaml");
  MultibodySystem sys(m);
  for (unsigned seed = 1; seed <= 4; ++seed) {
    VecX q, qd, g;
    perturbed_state(sys, seed, seed % 2 == 0, &q, &qd);
    sys.set_state(0, q, qd, VecX());
    sys.initialize_references();
    sys.evaluate_forces(&g);
    sys.evaluate_constraints(true, false);
    sys.fill_augmented();
    const int n = sys.num_coords();
    const MatX M = MatX(sys.augmented()).topLeftCorner(n, n);
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12 * M.cwiseAbs().maxCoeff());
    const double T = sys.kinetic_energy(), T_M = 0.5 * qd.dot(M * qd);
    EXPECT_NEAR(T_M, T, 1e-12 * T) << "seed " << seed;
  }
}

}  // namespace
}  // namespace gimbal
