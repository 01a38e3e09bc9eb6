// The generic battery every primitive constraint gets: the Jacobian against
// central differences (r and p perturbed freely, p not normalized), γ against a numerical second
// time derivative along a smooth path, and ν against the numerical Φ_t of the drivers.
#include <cmath>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "common/math/euler_params.h"
#include "solver/constraints/primitives.h"

namespace gimbal {
namespace {

struct Case {
  const char* name;
  Primitive prim;
};

// q(t) = q0 + q1 t + q2 t² for one body: a smooth path through arbitrary (non-unit) p.
struct Path {
  Eigen::Matrix<double, 7, 1> q0, q1, q2;
  Eigen::Matrix<double, 7, 1> q(double t) const { return q0 + q1 * t + q2 * t * t; }
  Eigen::Matrix<double, 7, 1> qd(double t) const { return q1 + 2 * q2 * t; }
  Eigen::Matrix<double, 7, 1> qdd() const { return 2 * q2; }
};

BodyKin kin_of(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd) {
  BodyKin k;
  k.r = q.head<3>();
  k.p = q.tail<4>();
  k.A = rotation_matrix(k.p);
  k.rd = qd.head<3>();
  k.pd = qd.tail<4>();
  return k;
}

// Driver functions of time used for the driver primitives: θ(t) = 0.3 + 0.7 t − 0.4 t².
// (For the screw, f is its constant offset z0, so it stays 0.1.)
void driver(double t, PrimitiveData* d, PrimitiveType type) {
  if (type != PrimitiveType::kAngleDriver && type != PrimitiveType::kAxialDriver) {
    d->f = 0.1;
    return;
  }
  d->f = 0.3 + 0.7 * t - 0.4 * t * t;
  d->fdot = 0.7 - 0.8 * t;
  d->fddot = -0.8;
}

class PrimitiveBattery : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    auto rand7 = [&](double scale) {
      Eigen::Matrix<double, 7, 1> v;
      for (int k = 0; k < 7; ++k) v[k] = scale * u(rng);
      return v;
    };
    pi_.q0 = rand7(1.0); pj_.q0 = rand7(1.0);
    pi_.q0.tail<4>() += Vec4(1.5, 0, 0, 0);  // keep p away from zero
    pj_.q0.tail<4>() += Vec4(0, 1.5, 0, 0);
    pi_.q1 = rand7(0.8); pj_.q1 = rand7(0.8);
    pi_.q2 = rand7(0.5); pj_.q2 = rand7(0.5);
    data_.s_i_local = Vec3(u(rng), u(rng), u(rng));
    data_.s_j_local = Vec3(u(rng), u(rng), u(rng));
    data_.C_i_local = frame_from_axis(Vec3(u(rng), u(rng), u(rng)));
    data_.C_j_local = frame_from_axis(Vec3(u(rng), u(rng), u(rng)));
    data_.length = 0.7;
    data_.pitch = 0.05;
  }
  // Row values of the primitive at time t along the paths.
  std::vector<ConstraintRow> eval(double t, Terms terms) {
    PrimitiveData d = data_;
    driver(t, &d, GetParam().prim.type);
    std::vector<ConstraintRow> rows(3);
    evaluate_primitive(GetParam().prim, d, kin_of(pi_.q(t), pi_.qd(t)), kin_of(pj_.q(t), pj_.qd(t)), terms,
                       rows.data());
    rows.resize(GetParam().prim.rows());
    return rows;
  }
  Path pi_, pj_;
  PrimitiveData data_;
};

TEST_P(PrimitiveBattery, JacobianMatchesCentralDifference) {
  const double t = 0.37, h = 1e-6;
  const auto rows = eval(t, Terms::kJacobian);
  PrimitiveData d = data_;
  driver(t, &d, GetParam().prim.type);
  for (int body = 0; body < 2; ++body)
    for (int c = 0; c < 7; ++c) {
      auto qi = pi_.q(t), qj = pj_.q(t);
      auto& qx = body == 0 ? qi : qj;
      std::vector<ConstraintRow> plus(3), minus(3);
      qx[c] += h;
      evaluate_primitive(GetParam().prim, d, kin_of(qi, pi_.qd(t)), kin_of(qj, pj_.qd(t)), Terms::kResidual, plus.data());
      qx[c] -= 2 * h;
      evaluate_primitive(GetParam().prim, d, kin_of(qi, pi_.qd(t)), kin_of(qj, pj_.qd(t)), Terms::kResidual, minus.data());
      for (size_t r = 0; r < rows.size(); ++r) {
        const double fd = (plus[r].Phi - minus[r].Phi) / (2 * h);
        const double an = body == 0 ? rows[r].Phi_qi[c] : rows[r].Phi_qj[c];
        // central difference error O(h²) ~ 1e-12, rounding ~ 1e-16/h = 1e-10
        EXPECT_NEAR(an, fd, 1e-7 * (1 + std::abs(fd))) << "row " << r << " body " << body << " coord " << c;
      }
    }
}

TEST_P(PrimitiveBattery, GammaMatchesSecondTimeDerivative) {
  const double t = 0.37, h = 1e-4;
  const auto rows = eval(t, Terms::kVelocity);
  const auto rp = eval(t + h, Terms::kResidual), r0 = eval(t, Terms::kResidual), rm = eval(t - h, Terms::kResidual);
  for (size_t r = 0; r < rows.size(); ++r) {
    const double Phi_dd = (rp[r].Phi - 2 * r0[r].Phi + rm[r].Phi) / (h * h);
    const double Phi_q_qdd = rows[r].Phi_qi.dot(pi_.qdd().transpose()) + rows[r].Phi_qj.dot(pj_.qdd().transpose());
    // γ = Φ_q q̈ − Φ̈; second difference error O(h²)·Φ'''' ~ 1e-7, rounding 1e-16/h² ~ 1e-8
    EXPECT_NEAR(rows[r].gamma, Phi_q_qdd - Phi_dd, 2e-5 * (1 + std::abs(Phi_dd))) << "row " << r;
  }
}

TEST_P(PrimitiveBattery, NuIsMinusPartialTimeDerivative) {
  // Hold q fixed, vary t only: Φ_t by central difference, ν = −Φ_t.
  const double t = 0.37, h = 1e-6;
  PrimitiveData d = data_;
  std::vector<ConstraintRow> rows(3), plus(3), minus(3);
  const BodyKin ki = kin_of(pi_.q(t), pi_.qd(t)), kj = kin_of(pj_.q(t), pj_.qd(t));
  driver(t, &d, GetParam().prim.type);
  evaluate_primitive(GetParam().prim, d, ki, kj, Terms::kVelocity, rows.data());
  driver(t + h, &d, GetParam().prim.type);
  evaluate_primitive(GetParam().prim, d, ki, kj, Terms::kResidual, plus.data());
  driver(t - h, &d, GetParam().prim.type);
  evaluate_primitive(GetParam().prim, d, ki, kj, Terms::kResidual, minus.data());
  for (int r = 0; r < GetParam().prim.rows(); ++r)
    EXPECT_NEAR(rows[r].nu, -(plus[r].Phi - minus[r].Phi) / (2 * h), 1e-7) << "row " << r;
}

TEST_P(PrimitiveBattery, PartialEvaluationsEqualTheFullOne) {
  for (double t : {0.0, 0.37, 1.3}) {
    const auto full = eval(t, Terms::kVelocity), jac = eval(t, Terms::kJacobian), res = eval(t, Terms::kResidual);
    const auto gam = eval(t, Terms::kGamma);
    for (size_t r = 0; r < full.size(); ++r) {
      // γ alone (ȧ by B_times, without forming B): the same to rounding
      EXPECT_EQ(gam[r].Phi, full[r].Phi) << "row " << r << " t " << t;
      EXPECT_EQ(gam[r].nu, full[r].nu) << "row " << r << " t " << t;
      EXPECT_NEAR(gam[r].gamma, full[r].gamma, 1e-12 * (1 + std::abs(full[r].gamma))) << "row " << r << " t " << t;
      EXPECT_EQ(res[r].Phi, full[r].Phi) << "row " << r << " t " << t;
      EXPECT_EQ(jac[r].Phi, full[r].Phi) << "row " << r << " t " << t;
      EXPECT_EQ(jac[r].Phi_qi, full[r].Phi_qi) << "row " << r << " t " << t;
      EXPECT_EQ(jac[r].Phi_qj, full[r].Phi_qj) << "row " << r << " t " << t;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllPrimitives, PrimitiveBattery,
    ::testing::Values(Case{"spherical", Primitive::spherical()},
                      Case{"dot1_fh", Primitive::dot1(Axis::f, Axis::h)},
                      Case{"dot1_hg", Primitive::dot1(Axis::h, Axis::g)},
                      Case{"dot2_f", Primitive::dot2(Axis::f)},
                      Case{"dot2_h", Primitive::dot2(Axis::h)},
                      Case{"distance", Primitive::distance()},
                      Case{"angle_driver", Primitive::angle_driver()},
                      Case{"axial_driver", Primitive::axial_driver()},
                      Case{"screw", Primitive::screw()}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(RelativeAngle, RotationAboutAxisGivesThatAngle) {
  PrimitiveData d;
  d.C_i_local = frame_from_axis(Vec3(0.3, -0.2, 0.9));
  d.C_j_local = d.C_i_local;
  BodyKin i, j;
  const Vec3 h = d.C_i_local.col(2);
  for (double a : {-3.0, -1.0, 0.0, 0.5, 2.9}) {
    j.p = from_axis_angle(h, a);
    j.A = rotation_matrix(j.p);
    EXPECT_NEAR(relative_angle(d, i, j), a, 1e-14);
  }
}

}  // namespace
}  // namespace gimbal
