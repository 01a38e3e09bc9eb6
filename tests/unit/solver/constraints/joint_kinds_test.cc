// The battery every row of the joint-kind table gets, run through the
// assembled system: row count = 6 − dof, zero residual in the configuration the joint was
// defined in, the system's sparse Jacobian against central differences of its Φ, and the reported
// reaction (F, T on body2) against the virtual work of the multipliers.
#include <random>

#include <gtest/gtest.h>

#include "common/math/euler_params.h"
#include "solver/assemble/system.h"
#include "solver/constraints/joint_kinds.h"
#include "solver/solve/initial_assembly.h"
#include "tests/support/model_builder.h"

namespace gimbal {
namespace {

class JointKindTest : public ::testing::TestWithParam<std::string> {
 protected:
  // Two bodies in general poses; the joint joins body "a" (body1) to body "b" (body2).
  Model make_model(bool body1_is_ground) {
    Model m;
    m.gravity.setZero();
    const int a = body1_is_ground ? kGround
                                  : test::add_body(&m, "a", 2.0, Vec3(0.1, 0.2, 0.25), Vec3(0.3, -0.2, 0.5),
                                                   from_axis_angle(Vec3(1, 2, 3), 0.7));
    const int b = test::add_body(&m, "b", 1.5, Vec3(0.3, 0.2, 0.15), Vec3(1.0, 0.4, -0.3),
                                 from_axis_angle(Vec3(-1, 0.5, 2), 1.9));
    const Vec3 axis = Vec3(0.2, -0.6, 0.77).normalized();
    const Vec3 axis2 = axis.cross(Vec3(1, 0, 0)).normalized();  // ⟂ axis (universal)
    const int j = test::add_joint(&m, "j", GetParam(), a, b, Vec3(0.6, 0.1, 0.2), axis, axis2);
    if (GetParam() == "distance") {
      m.joints[j].frame_j.s_local += Vec3(0.2, 0.1, -0.3);  // distinct points
      Mat3 A = rotation_matrix(m.bodies[b].p0);
      const Vec3 ri = a < 0 ? Vec3::Zero() : m.bodies[a].r0;
      const Mat3 Ai = a < 0 ? Mat3::Identity() : rotation_matrix(m.bodies[a].p0);
      m.joints[j].distance = (m.bodies[b].r0 + A * m.joints[j].frame_j.s_local - ri - Ai * m.joints[j].frame_i.s_local).norm();
    }
    if (GetParam() == "screw") m.joints[j].pitch = 0.05;
    return m;
  }
};

TEST_P(JointKindTest, RowsEqualSixMinusDof) {
  const JointKindInfo& k = joint_kinds().at(find_joint_kind(GetParam()));
  int rows = 0;
  for (const auto& p : k.primitives) rows += p.rows();
  EXPECT_EQ(rows, 6 - k.dof);
}

TEST_P(JointKindTest, ResidualIsZeroWhereDefined) {
  for (bool ground : {false, true}) {
    const Model m = make_model(ground);
    MultibodySystem sys(m);
    VecX q, qd;
    initial_coordinates(m, &q, &qd);
    sys.set_state(0, q, qd, VecX());
    sys.initialize_references();
    sys.evaluate_constraints(true, false);
    EXPECT_LT(sys.Phi().cwiseAbs().maxCoeff(), 1e-14) << (ground ? "body1 = ground" : "two bodies");
  }
}

TEST_P(JointKindTest, SystemJacobianMatchesCentralDifference) {
  const Model m = make_model(false);
  MultibodySystem sys(m);
  VecX q, qd;
  initial_coordinates(m, &q, &qd);
  q += 0.05 * VecX::LinSpaced(q.size(), -1, 1);  // off the constraint manifold, p not unit
  sys.set_state(0, q, qd, VecX());
  sys.initialize_references();
  sys.evaluate_constraints(true, false);
  const MatX J = MatX(sys.Phi_q());
  const double h = 1e-6;
  for (int c = 0; c < q.size(); ++c) {
    VecX qp = q, qm = q;
    qp[c] += h;
    qm[c] -= h;
    sys.set_state(0, qp, qd, VecX());
    sys.evaluate_constraints(false, false);
    const VecX Pp = sys.Phi();
    sys.set_state(0, qm, qd, VecX());
    sys.evaluate_constraints(false, false);
    const VecX fd = (Pp - sys.Phi()) / (2 * h);
    EXPECT_LT((J.col(c) - fd).cwiseAbs().maxCoeff(), 1e-7) << "column " << c;
  }
}

TEST_P(JointKindTest, ReactionDoesTheVirtualWorkOfTheMultipliers) {
  // For any λ and any rigid virtual motion of body2 (δr, δθ), the work of the reported F (at the
  // joint point) and T must equal that of the generalized reaction −Φ_{q_j}ᵀλ.
  const Model m = make_model(false);
  MultibodySystem sys(m);
  VecX q, qd;
  initial_coordinates(m, &q, &qd);
  sys.set_state(0, q, qd, VecX());
  sys.initialize_references();
  sys.evaluate_constraints(true, false);
  std::mt19937 rng(5);
  std::normal_distribution<double> n;
  VecX lambda(sys.num_rows());
  for (int r = 0; r < lambda.size(); ++r) lambda[r] = sys.row_joint(r) >= 0 ? n(rng) : 0.0;
  std::vector<Reaction> reac;
  sys.reactions(lambda, &reac);
  const int b = 1;  // body2 "b"
  const Vec4 p = q.segment<4>(7 * b + 3);
  const Vec3 s = rotation_matrix(p) * m.joints[0].frame_j.s_local;
  const MatX J = MatX(sys.Phi_q());
  for (int trial = 0; trial < 5; ++trial) {
    const Vec3 dr(n(rng), n(rng), n(rng)), dth(n(rng), n(rng), n(rng));
    VecX dq = VecX::Zero(q.size());
    dq.segment<3>(7 * b) = dr;
    dq.segment<4>(7 * b + 3) = 0.5 * E_matrix(p).transpose() * dth;  // δp = ½ Eᵀ δθ
    const double work_lambda = -(lambda.transpose() * J * dq)(0);
    const double work_reaction = reac[0].force.dot(dr + dth.cross(s)) + reac[0].torque.dot(dth);
    EXPECT_NEAR(work_reaction, work_lambda, 1e-12 * (1 + std::abs(work_lambda)));
  }
}

INSTANTIATE_TEST_SUITE_P(AllKinds, JointKindTest, ::testing::ValuesIn(joint_kind_names()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace gimbal
