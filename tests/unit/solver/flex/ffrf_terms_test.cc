// The floating-frame inertia terms against a numerical Lagrangian of the same discretized body
// (docs/flexible.md §3, here for the consistent mass): the kinetic energy is computed directly
// from the FE DOF velocities of an L-shaped 3-D frame with non-zero modal coordinates; its second
// derivative in q̇ is the mass matrix, ∂T/∂q − d/dt ∂T/∂q̇ the quadratic-velocity force. Both forms
// (Gauss points, nodal M_FE) are checked; then the rigid-body inertia against closed forms,
// Galilean invariance, gravity's virtual power and the absence of allocation.
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "common/math/euler_params.h"
#include "solver/flex/ffrf_terms.h"
#include "solver/flex/modal_body.h"
#include "solver/flex/modes.h"
#include "tests/support/flex_beams.h"
#include "tests/support/malloc_counter.h"


namespace gimbal::flex {
namespace {

using test::kSteelE;
using test::kSteelG;
using test::kSteelRho;

// An L-shaped frame out of the body axes' planes, tube section, rotary inertia on: S0, J0 and
// every coupling block are general.
BeamSpec l_frame() {
  BeamSpec s;
  BeamPolyline p;
  p.points_local = {Vec3(0.1, -0.2, 0.5), Vec3(1.3, 0, 0.5), Vec3(1.4, 0.8, 0.9)};
  p.elements = {3, 2};
  s.polylines = {p};
  s.section.shape = SectionShape::kTube;
  s.section.diameter = 0.06, s.section.wall = 0.004;
  s.section.up_local = Vec3(0.1, 0.2, 1);
  s.material.E = 7e10, s.material.G = 2.6e10, s.material.density = 2700;
  s.rotary_inertia = true;
  return s;
}

struct Fixture {
  BeamModel model = assemble_beam(l_frame());
  ModeSet modes = free_free_modes(model.K, model.M, model.nodes_local, 5, {});
  int m() const { return static_cast<int>(modes.Phi.cols()); }
  // Shapes with a rigid part added, Φ + T(0) C (as a modal file of another program may give, not
  // M-orthogonal to rigid motion): then Ct, D0 ≠ 0 and Maa ≠ I, and their terms are exercised.
  void add_rigid_part() {
    std::mt19937 rng(3);
    std::normal_distribution<double> n01;
    const MatX C = MatX::NullaryExpr(6, m(), [&] { return 0.05 * n01(rng); });
    modes.Phi += rigid_modes(model.nodes_local) * C;
  }
};

// The invariants of the fixture's model with its 5 modes.
InertiaInvariants invariants_of(const Fixture& f, InertiaForm form = InertiaForm::kGaussPoints) {
  ModalOptions opts;
  opts.modes = f.m();
  opts.inertia = form;
  return build_modal_body(f.model, opts).inertia;
}

using KineticEnergy = std::function<double(const VecX& q, const VecX& qd)>;

// T of the Gauss-point form, from the FE DOF values: each mass point's global velocity
// ṙ + B(p, s̄ + u) ṗ + A u̇ and angular velocity 2Gṗ + θ̇, u = P_g x_e, x = Φ a.
KineticEnergy points_energy(const Fixture& f) {
  return [&f](const VecX& q, const VecX& qd) {
    const Vec4 p = q.segment<4>(3), pd = qd.segment<4>(3);
    const Mat3 A = rotation_matrix(p);
    const Vec3 w = 2 * G_matrix(p) * pd;
    const VecX x = f.modes.Phi * q.tail(f.m()), xd = f.modes.Phi * qd.tail(f.m());
    double T = 0;
    for (const MassPoint& mp : f.model.mass_points) {
      Eigen::Matrix<double, 12, 1> xe, xde;
      const auto d = f.model.element_dofs(mp.element);
      for (int i = 0; i < 12; ++i) xe[i] = x[d[i]], xde[i] = xd[d[i]];
      const Vec3 u = mp.s_local + mp.P.topRows<3>() * xe;
      const Vec3 v = qd.head<3>() + B_matrix(p, u) * pd + A * (mp.P.topRows<3>() * xde);
      const Vec3 wg = w + mp.P.bottomRows<3>() * xde;
      T += 0.5 * mp.mass * v.squaredNorm() + 0.5 * wg.dot(mp.J_local * wg);
    }
    return T;
  };
}

// T = ½ ẋᵀ M_FE ẋ with the nodes' DOF velocities: translation Aᵀ(ṙ + B(p, ū_k) ṗ + A Φ_k ȧ),
// rotation 2Gṗ + Ψ_k ȧ (the literal T(a) form of docs/flexible.md §3).
KineticEnergy nodal_energy(const Fixture& f) {
  return [&f](const VecX& q, const VecX& qd) {
    const Vec4 p = q.segment<4>(3), pd = qd.segment<4>(3);
    const Mat3 A = rotation_matrix(p);
    const Vec3 w = 2 * G_matrix(p) * pd;
    const VecX x = f.modes.Phi * q.tail(f.m()), xd = f.modes.Phi * qd.tail(f.m());
    VecX xdot(f.model.num_dofs());
    for (int k = 0; k < f.model.num_nodes(); ++k) {
      const Vec3 u = f.model.nodes_local[k] + x.segment<3>(6 * k);
      xdot.segment<3>(6 * k) = A.transpose() * (qd.head<3>() + B_matrix(p, u) * pd + A * xd.segment<3>(6 * k));
      xdot.segment<3>(6 * k + 3) = w + xd.segment<3>(6 * k + 3);
    }
    return 0.5 * xdot.dot(f.model.M * xdot);
  };
}

// ∂²T/∂q̇² by polarization (exact for T quadratic in q̇).
MatX mass_of(const KineticEnergy& T, const VecX& q) {
  const int n = static_cast<int>(q.size());
  MatX M(n, n);
  VecX e = VecX::Zero(n);
  std::vector<double> Ti(n);
  for (int i = 0; i < n; ++i) Ti[i] = T(q, VecX::Unit(n, i));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = i == j ? 2 * Ti[i] : T(q, VecX::Unit(n, i) + VecX::Unit(n, j)) - Ti[i] - Ti[j];
  return M;
}

// Q_v = ∂T/∂q − d/dt(∂T/∂q̇)|_{q̈=0}, central differences (h = 1e-6, 1e-5).
VecX lagrange_qv(const KineticEnergy& T, const VecX& q, const VecX& qd) {
  const int n = static_cast<int>(q.size());
  VecX dTdq(n);
  const double h = 1e-6;
  for (int i = 0; i < n; ++i) dTdq[i] = (T(q + h * VecX::Unit(n, i), qd) - T(q - h * VecX::Unit(n, i), qd)) / (2 * h);
  const double ht = 1e-5;
  const VecX dtp = (mass_of(T, q + ht * qd) - mass_of(T, q - ht * qd)) / (2 * ht) * qd;
  return dTdq - dtp;
}

// q̈ of M q̈ = Q + 2pλ with pᵀ p̈ = −ṗᵀṗ (the Euler-parameter normalization).
VecX constrained_acc(const MatX& M, const VecX& Q, const VecX& q, const VecX& qd) {
  const int n = static_cast<int>(q.size());
  MatX KK = MatX::Zero(n + 1, n + 1);
  KK.topLeftCorner(n, n) = M;
  KK.block(n, 3, 1, 4) = 2 * q.segment<4>(3).transpose();
  KK.block(3, n, 4, 1) = 2 * q.segment<4>(3);
  VecX rhs(n + 1);
  rhs << Q, -2 * qd.segment<4>(3).squaredNorm();
  return KK.fullPivLu().solve(rhs).head(n);
}

struct Analytic {
  MatX M;   // Lqᵀ 𝕄 Lq
  VecX Qv;  // Lqᵀ Q_v
};

// The evaluator's terms mapped to q = [r; p; a]: w = Lq q̇, Lq = blockdiag(Aᵀ, 2G, I).
Analytic analytic(const InertiaInvariants& inv, const VecX& q, const VecX& qd) {
  const int m = inv.m;
  const Vec4 p = q.segment<4>(3);
  const Mat3 A = rotation_matrix(p);
  MatX Lq = MatX::Zero(6 + m, 7 + m);
  Lq.topLeftCorner<3, 3>() = A.transpose();
  Lq.block<3, 4>(3, 3) = 2 * G_matrix(p);
  Lq.bottomRightCorner(m, m).setIdentity();
  const VecX w = Lq * qd;
  FfrfTerms t = make_ffrf_terms(inv);
  evaluate_ffrf(inv, q.tail(m), qd.tail(m), w.head<3>(), w.segment<3>(3), &t);
  MatX Mb(6 + m, 6 + m);
  assemble_body_mass(inv, t, &Mb);
  VecX Qb(6 + m);
  Qb << t.Qv_v, t.Qv_w, t.Qv_a;
  return {Lq.transpose() * Mb * Lq, Lq.transpose() * Qb};
}

// A state with large elastic deformation (|Φ a| ≈ 5 % of the frame's size) and fast motion.
void random_state(int m, std::mt19937* rng, VecX* q, VecX* qd) {
  std::normal_distribution<double> n01;
  *q = VecX(7 + m);
  *qd = VecX(7 + m);
  Vec4 p(n01(*rng), n01(*rng), n01(*rng), n01(*rng));
  p.normalize();
  Vec4 pd(n01(*rng), n01(*rng), n01(*rng), n01(*rng));
  pd -= p * p.dot(pd);
  *q << n01(*rng), n01(*rng), n01(*rng), p, VecX::NullaryExpr(m, [&] { return 0.15 * n01(*rng); });
  *qd << 2 * n01(*rng), 2 * n01(*rng), 2 * n01(*rng), 2 * pd, VecX::NullaryExpr(m, [&] { return 3 * n01(*rng); });
}

void expect_matches_lagrangian(const InertiaInvariants& inv, const KineticEnergy& T, const char* form) {
  std::mt19937 rng(14);
  for (int trial = 0; trial < 3; ++trial) {
    VecX q, qd;
    random_state(inv.m, &rng, &q, &qd);
    const Analytic an = analytic(inv, q, qd);
    const MatX Mn = mass_of(T, q);
    // mass matrix on the tangent space of |p| = 1 (the two T differ only along p)
    MatX Pt = MatX::Identity(q.size(), q.size());
    Pt.block<4, 4>(3, 3) -= q.segment<4>(3) * q.segment<4>(3).transpose();
    const double dM = (Pt * (an.M - Mn) * Pt).cwiseAbs().maxCoeff() / Mn.cwiseAbs().maxCoeff();
    // constrained accelerations under the same applied force (some elastic, some arbitrary)
    std::normal_distribution<double> n01;
    VecX Q = VecX::NullaryExpr(q.size(), [&] { return 5 * n01(rng); });
    const VecX acc_n = constrained_acc(Mn, Q + lagrange_qv(T, q, qd), q, qd);
    const VecX acc_a = constrained_acc(an.M, Q + an.Qv, q, qd);
    const double dA = (acc_n - acc_a).cwiseAbs().maxCoeff() / acc_n.cwiseAbs().maxCoeff();
    std::printf("  %s, state %d: mass matrix %.1e, constrained accelerations %.1e (relative)\n", form, trial, dM, dA);
    // Measured (2026-12-17): mass 1e-16 … 3e-16 (rounding), accelerations 3e-10 … 2e-9 (the
    // central differences of ∂T/∂q and d/dt ∂T/∂q̇).
    EXPECT_LT(dM, 1e-10);
    EXPECT_LT(dA, 1e-6);
  }
}

TEST(FfrfTerms, GaussPointFormMatchesTheNumericalLagrangian) {
  const Fixture f;
  expect_matches_lagrangian(invariants_of(f), points_energy(f), "Gauss points");
}

TEST(FfrfTerms, ShapesWithARigidPartMatchTheNumericalLagrangian) {
  Fixture f;
  f.add_rigid_part();
  std::vector<Vec3> s;
  std::vector<double> mass;
  std::vector<Mat3> J;
  MatX Phi_sites(6 * f.model.mass_points.size(), f.m()), Phi_e(12, f.m());
  for (const MassPoint& mp : f.model.mass_points) {
    const auto d = f.model.element_dofs(mp.element);
    for (int i = 0; i < 12; ++i) Phi_e.row(i) = f.modes.Phi.row(d[i]);
    Phi_sites.middleRows<6>(6 * s.size()) = mp.P * Phi_e;
    s.push_back(mp.s_local), mass.push_back(mp.mass), J.push_back(mp.J_local);
  }
  const InertiaInvariants inv = compute_invariants(s, point_mass_matrix(mass, J), Phi_sites);
  EXPECT_GT(inv.Ct.norm(), 0.01 * std::sqrt(inv.mass));
  EXPECT_GT(inv.D0.norm(), 0.01 * std::sqrt(inv.J0.norm()));
  expect_matches_lagrangian(inv, points_energy(f), "rigid part, Gauss points");
  const InertiaInvariants inv_n = compute_invariants(f.model.nodes_local, f.model.M.sparseView(), f.modes.Phi);
  expect_matches_lagrangian(inv_n, nodal_energy(f), "rigid part, nodal M_FE");
}

TEST(FfrfTerms, NodalFormMatchesTheNumericalLagrangian) {
  const Fixture f;
  const InertiaInvariants inv = invariants_of(f, InertiaForm::kNodalConsistent);
  EXPECT_GT(inv.Delta.norm(), 1e-6 * inv.S1.norm());  // this form has the v' terms: they are tested too
  expect_matches_lagrangian(inv, nodal_energy(f), "nodal M_FE");
}

// The reduced model's rigid-body inertia is the exact one of the prism (consistent mass, not
// lumped): m = ρAL, S0 = m c, J0 = ∫ρA(|s|²I − ssᵀ)dx + ρL λᵀ diag(Ip, Iy, Iz) λ with the rotary
// inertia on (without it the ρL Iy, ρL Iz terms of the transverse axes are absent, as in the E-B
// consistent mass). Lumped masses at the 24 elements' nodes miss J0 by 2h²/L² about the centre.
TEST(FfrfTerms, RigidInertiaIsThePrismsExactly) {
  test::BarData d;
  const Vec3 x0(0.5, -0.3, 0.8);
  for (bool rotary : {false, true}) {
    BeamSpec spec = test::steel_bar(24, d, x0);
    spec.rotary_inertia = rotary;
    const ModalBody body = build_modal_body(spec, 4, false, {});
    const InertiaInvariants& inv = body.inertia;
    const double m = kSteelRho * d.A() * d.L;
    const Vec3 c = x0 + Vec3(d.L / 2, 0, 0);
    Mat3 sst = c * c.transpose();
    sst(0, 0) += d.L * d.L / 12;  // ⟨x²⟩ = x_c² + L²/12
    Mat3 J = m * (sst.trace() * Mat3::Identity() - sst);
    J(0, 0) += kSteelRho * d.L * d.Ip();
    if (rotary) J(1, 1) += kSteelRho * d.L * d.Iy(), J(2, 2) += kSteelRho * d.L * d.Iz();
    EXPECT_NEAR(inv.mass, m, 1e-12 * m);
    EXPECT_LT((inv.S0 - m * c).norm(), 1e-12 * m * c.norm());
    EXPECT_LT((inv.J0 - J).norm(), 1e-12 * J.norm()) << "rotary inertia " << rotary;
  }
  // Lumped (nodal) masses: about the centre, J_lumped/J_exact − 1 = 2 h²/L² (= 1/288 at 24 elements).
  const BeamModel model = assemble_beam(test::steel_bar(24, d));
  double Jl = 0, h = d.L / 24, m_el = kSteelRho * d.A() * h;
  for (int k = 0; k <= 24; ++k) Jl += (k == 0 || k == 24 ? 0.5 : 1.0) * m_el * std::pow(k * h - d.L / 2, 2);
  const double Jx = kSteelRho * d.A() * d.L * d.L * d.L / 12;
  EXPECT_NEAR(Jl / Jx - 1, 2 * h * h / (d.L * d.L), 1e-12);
}

// Free-free modes are M-orthogonal to the rigid modes, so Ct = D0 = 0 and Maa = I (the frame is a
// Tisserand-like frame at a = 0); lumped masses at the nodes lose that (printed for docs §3).
TEST(FfrfTerms, FreeFreeModesDecoupleFromTheFrameAtZeroDeformation) {
  const Fixture f;
  const InertiaInvariants inv = invariants_of(f);
  EXPECT_LT(inv.Ct.norm(), 1e-12 * std::sqrt(inv.mass));
  EXPECT_LT(inv.D0.norm(), 1e-12 * std::sqrt(inv.J0.norm()));
  EXPECT_LT((inv.Maa - MatX::Identity(inv.m, inv.m)).norm(), 1e-12);
  // The same with the masses lumped at the nodes (row sums of M's translations) for method.md's
  // 24-element bar and 10 modes: measured |Ct|/√m = 1.4e-2, |D0|/√|J0| = 1.8e-2, |Maa − I| = 0.145
  // (a lumped model sees its higher modes with up to 10 % wrong modal mass, and couples them).
  const BeamModel bar = assemble_beam(test::steel_bar(24));
  const ModeSet ms = free_free_modes(bar.K, bar.M, bar.nodes_local, 10, {});
  std::vector<double> lumped(bar.num_nodes(), 0);
  for (int k = 0; k < bar.num_nodes(); ++k)
    for (int l = 0; l < bar.num_nodes(); ++l) lumped[k] += bar.M.block<3, 3>(6 * k, 6 * l).trace() / 3;
  const InertiaInvariants lump = compute_invariants(
      bar.nodes_local, point_mass_matrix(lumped, std::vector<Mat3>(lumped.size(), Mat3::Zero())), ms.Phi);
  const double ct = lump.Ct.norm() / std::sqrt(lump.mass), d0 = lump.D0.norm() / std::sqrt(lump.J0.norm());
  const double maa = (lump.Maa - MatX::Identity(10, 10)).norm();
  std::printf("  lumped at the nodes: |Ct|/sqrt(m) = %.2e, |D0|/sqrt|J0| = %.2e, |Maa - I| = %.2e\n", ct, d0, maa);
  EXPECT_GT(maa, 1e-3);
}

// Galilean invariance of the Gauss-point form: Q_v does not depend on v' (Δ = 0 to rounding).
TEST(FfrfTerms, GaussPointFormIsGalileanInvariant) {
  const Fixture f;
  const InertiaInvariants inv = invariants_of(f);
  EXPECT_LT(inv.Delta.norm(), 1e-13 * inv.S1.norm());
  std::mt19937 rng(5);
  VecX q, qd;
  random_state(inv.m, &rng, &q, &qd);
  FfrfTerms t0 = make_ffrf_terms(inv), t1 = make_ffrf_terms(inv);
  const Vec3 w(0.7, -1.2, 2.0);
  evaluate_ffrf(inv, q.tail(inv.m), qd.tail(inv.m), Vec3::Zero(), w, &t0);
  evaluate_ffrf(inv, q.tail(inv.m), qd.tail(inv.m), Vec3(30, -20, 10), w, &t1);
  EXPECT_LT((t0.Qv_w - t1.Qv_w).norm(), 1e-12 * t0.Qv_w.norm());
  EXPECT_LT((t0.Qv_a - t1.Qv_a).norm(), 1e-12 * t0.Qv_a.norm());
}

// Gravity on the deformed body: Q·w equals the power Σ m_g g·ẋ_g of the mass points.
TEST(FfrfTerms, GravityForceHasTheVirtualPowerOfGravity) {
  const Fixture f;
  const InertiaInvariants inv = invariants_of(f);
  std::mt19937 rng(8);
  VecX q, qd;
  random_state(inv.m, &rng, &q, &qd);
  const Vec4 p = q.segment<4>(3), pd = qd.segment<4>(3);
  const Mat3 A = rotation_matrix(p);
  const Vec3 g(0, 0, -9.81), w = 2 * G_matrix(p) * pd, v = A.transpose() * qd.head<3>();
  FfrfTerms t = make_ffrf_terms(inv);
  evaluate_ffrf(inv, q.tail(inv.m), qd.tail(inv.m), v, w, &t);
  Vec3 Qv = Vec3::Zero(), Qw = Vec3::Zero();
  VecX Qa = VecX::Zero(inv.m);
  add_gravity(inv, t, A.transpose() * g, &Qv, &Qw, &Qa);
  const double power_modal = Qv.dot(v) + Qw.dot(w) + Qa.dot(qd.tail(inv.m));
  double power = 0;
  const VecX x = f.modes.Phi * q.tail(inv.m), xd = f.modes.Phi * qd.tail(inv.m);
  for (const MassPoint& mp : f.model.mass_points) {
    Eigen::Matrix<double, 12, 1> xe, xde;
    const auto d = f.model.element_dofs(mp.element);
    for (int i = 0; i < 12; ++i) xe[i] = x[d[i]], xde[i] = xd[d[i]];
    const Vec3 u = mp.s_local + mp.P.topRows<3>() * xe;
    power += mp.mass * g.dot(qd.head<3>() + B_matrix(p, u) * pd + A * (mp.P.topRows<3>() * xde));
  }
  EXPECT_NEAR(power_modal, power, 1e-12 * std::abs(power));
}

// The evaluator allocates nothing once its terms are made (the step loop rule).
TEST(FfrfTerms, EvaluationDoesNotAllocate) {
  const Fixture f;
  const InertiaInvariants inv = invariants_of(f);
  FfrfTerms t = make_ffrf_terms(inv);
  MatX Mb(6 + inv.m, 6 + inv.m);
  const VecX a = VecX::Constant(inv.m, 0.1), ad = VecX::Constant(inv.m, -0.3);
  Vec3 Qv = Vec3::Zero(), Qw = Vec3::Zero();
  VecX Qa = VecX::Zero(inv.m);
  long allocations = 0;
  {
    test::MallocCounter counter;
    for (int i = 0; i < 10; ++i) {
      evaluate_ffrf(inv, a, ad, Vec3(1, 2, 3), Vec3(0.1, 0.2, 0.3), &t);
      assemble_body_mass(inv, t, &Mb);
      add_gravity(inv, t, Vec3(0, 0, -9.81), &Qv, &Qw, &Qa);
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  {
    test::MallocCounter counter;  // the counter counts: a heap vector made in the window is seen
    VecX probe(1000);
    probe.setZero();
    EXPECT_GE(counter.count(), 1);
  }
}

}  // namespace
}  // namespace gimbal::flex
