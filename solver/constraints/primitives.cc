#include "solver/constraints/primitives.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "common/math/euler_params.h"

namespace gimbal {
namespace {

Vec3 axis_col(const Mat3& C, Axis ax) { return C.col(static_cast<int>(ax)); }

// The deformation of a joint axis of one side (null on a rigid body; model/attachment.h).
const Mat3X* axis_modes(const AttachmentModes* m, Axis ax) { return axis_modes(m, static_cast<int>(ax)); }

// The kernels are instantiated twice: Flex = false is the rigid fast path (no modal terms are
// compiled in), Flex = true when either body is flexible (marker.h, docs/method.md §7.5).
template <bool Flex>
using Vector = std::conditional_t<Flex, BodyVector, RigidBodyVector>;

template <bool Flex>
Vector<Flex> vec(const BodyKin& b, const Vec3& a_local, const Mat3X* D, Terms terms) {
  if constexpr (Flex) return body_vector(b, a_local, D, terms);
  else return rigid_body_vector(b, a_local, terms);
}

// Adds c' ∂v/∂a to a modal row (Flex only).
template <bool Flex>
void modal(ModalRow* row, const Eigen::Matrix<double, 1, 3>& c, const Vector<Flex>& v) {
  if constexpr (Flex) add_modal(row, c, v);
}

// d_ij = r_j + A_j s'ⱼ − r_i − A_i s'ᵢ and its pieces (method.md §3 notation).
template <bool Flex>
struct Separation {
  Vector<Flex> si, sj;
  Vec3 d, d_dot;
};

template <bool Flex>
Separation<Flex> separation(const PrimitiveData& data, const BodyKin& i, const BodyKin& j, Terms terms) {
  Separation<Flex> s;
  s.si = vec<Flex>(i, data.s_i_local, point_modes(data.modes_i), terms);
  s.sj = vec<Flex>(j, data.s_j_local, point_modes(data.modes_j), terms);
  s.d = j.r + s.sj.a - i.r - s.si.a;
  s.d_dot = wants_gamma(terms) ? Vec3(j.rd + s.sj.a_dot - i.rd - s.si.a_dot) : Vec3::Zero();
  return s;
}

void set_q(Row7* row, const Eigen::Matrix<double, 1, 3>& dr, const Eigen::Matrix<double, 1, 4>& dp) {
  row->head<3>() = dr;
  row->tail<4>() = dp;
}

// DP1: Φ = a_iᵀ b_j.  Φ_pi = b_jᵀ B_i, Φ_pj = a_iᵀ B_j,
// γ = −a_iᵀ B(ṗ_j) ṗ_j − b_jᵀ B(ṗ_i) ṗ_i − 2 ȧ_iᵀ ḃ_j   (method.md §3.1)
template <bool Flex>
void dot1(Axis ax_i, Axis ax_j, const PrimitiveData& data, const BodyKin& i, const BodyKin& j,
          Terms terms, ConstraintRow* out) {
  const Vector<Flex> a = vec<Flex>(i, axis_col(data.C_i_local, ax_i), axis_modes(data.modes_i, ax_i), terms);
  const Vector<Flex> b = vec<Flex>(j, axis_col(data.C_j_local, ax_j), axis_modes(data.modes_j, ax_j), terms);
  out->Phi = a.a.dot(b.a);
  if (wants_jacobian(terms)) {
    set_q(&out->Phi_qi, Eigen::RowVector3d::Zero(), b.a.transpose() * a.B);
    set_q(&out->Phi_qj, Eigen::RowVector3d::Zero(), a.a.transpose() * b.B);
    modal<Flex>(&out->Phi_ai, b.a.transpose(), a);
    modal<Flex>(&out->Phi_aj, a.a.transpose(), b);
  }
  if (wants_gamma(terms)) {
    out->gamma = -a.a.dot(b.Bdot_pd) - b.a.dot(a.Bdot_pd) - 2.0 * a.a_dot.dot(b.a_dot);
  }
}

// DP2: Φ = a_iᵀ d_ij.  Φ_ri = −a_iᵀ, Φ_pi = d_ijᵀ B(p_i,ā_i) − a_iᵀ B(p_i,s̄_i), Φ_rj = a_iᵀ,
// Φ_pj = a_iᵀ B(p_j,s̄_j);  γ = −a_iᵀ B(ṗ_j,s̄_j)ṗ_j + a_iᵀ B(ṗ_i,s̄_i)ṗ_i − d_ijᵀ B(ṗ_i,ā_i)ṗ_i
// − 2 ȧ_iᵀ ḋ_ij   (method.md §3.1)
template <bool Flex>
void dot2(Axis ax_i, const PrimitiveData& data, const Separation<Flex>& s, const BodyKin& i, Terms terms,
          ConstraintRow* out) {
  const Vector<Flex> a = vec<Flex>(i, axis_col(data.C_i_local, ax_i), axis_modes(data.modes_i, ax_i), terms);
  out->Phi = a.a.dot(s.d);
  if (wants_jacobian(terms)) {
    set_q(&out->Phi_qi, -a.a.transpose(), s.d.transpose() * a.B - a.a.transpose() * s.si.B);
    set_q(&out->Phi_qj, a.a.transpose(), a.a.transpose() * s.sj.B);
    modal<Flex>(&out->Phi_ai, s.d.transpose(), a);
    modal<Flex>(&out->Phi_ai, -a.a.transpose(), s.si);
    modal<Flex>(&out->Phi_aj, a.a.transpose(), s.sj);
  }
  if (wants_gamma(terms)) {
    out->gamma = -a.a.dot(s.sj.Bdot_pd) + a.a.dot(s.si.Bdot_pd) - s.d.dot(a.Bdot_pd) -
                 2.0 * a.a_dot.dot(s.d_dot);
  }
}

// Φ_a ȧ of a row on both sides (0 for rigid bodies).
double modal_rate(const ConstraintRow& row, const BodyKin& i, const BodyKin& j) {
  double rate = 0;
  if (row.Phi_ai.cols() > 0) rate += row.Phi_ai.dot(Eigen::Map<const Eigen::RowVectorXd>(i.ad, i.num_modes));
  if (row.Phi_aj.cols() > 0) rate += row.Phi_aj.dot(Eigen::Map<const Eigen::RowVectorXd>(j.ad, j.num_modes));
  return rate;
}

// *out += a x + b y for modal rows, any of which may be empty (a rigid side).
void add_combination(ModalRow* out, double a, const ModalRow& x, double b, const ModalRow& y) {
  const Eigen::Index m = std::max(x.cols(), y.cols());
  if (m == 0) return;
  if (out->cols() == 0) out->setZero(m);
  if (x.cols() > 0) *out += a * x;
  if (y.cols() > 0) *out += b * y;
}


template <bool Flex>
void evaluate(const Primitive& prim, const PrimitiveData& data, const BodyKin& i, const BodyKin& j, Terms terms,
              ConstraintRow* out) {
  switch (prim.type) {
    case PrimitiveType::kSpherical: {
      // Φ = r_i + A_i s'ᵢ − r_j − A_j s'ⱼ = −d_ij   ([P84] eq. 7); γ = −B(ṗ_i)ṗ_i + B(ṗ_j)ṗ_j
      const Separation<Flex> s = separation<Flex>(data, i, j, terms);
      for (int k = 0; k < 3; ++k) {
        ConstraintRow& row = out[k];
        row.clear();
        row.Phi = -s.d[k];
        if (wants_jacobian(terms)) {
          row.Phi_qi(k) = 1.0;
          row.Phi_qi.tail<4>() = s.si.B.row(k);
          row.Phi_qj(k) = -1.0;
          row.Phi_qj.tail<4>() = -s.sj.B.row(k);
          if constexpr (Flex) {
            if (s.si.AD.cols() > 0) row.Phi_ai = s.si.AD.row(k);
            if (s.sj.AD.cols() > 0) row.Phi_aj = -s.sj.AD.row(k);
          }
        }
        if (wants_gamma(terms)) row.gamma = -s.si.Bdot_pd[k] + s.sj.Bdot_pd[k];
      }
      return;
    }
    case PrimitiveType::kDot1:
      out->clear();
      dot1<Flex>(prim.a, prim.b, data, i, j, terms, out);
      return;
    case PrimitiveType::kDot2: {
      out->clear();
      const Separation<Flex> s = separation<Flex>(data, i, j, terms);
      dot2<Flex>(prim.a, data, s, i, terms, out);
      return;
    }
    case PrimitiveType::kAxialDriver: {
      // Φ = h_iᵀ d_ij − z(t):  ν = ż,  γ = γ_DP2 + z̈
      out->clear();
      const Separation<Flex> s = separation<Flex>(data, i, j, terms);
      dot2<Flex>(Axis::h, data, s, i, terms, out);
      out->Phi -= data.f;
      if (terms != Terms::kResidual) out->nu = data.fdot;
      if (wants_gamma(terms)) out->gamma += data.fddot;
      return;
    }
    case PrimitiveType::kDistance: {
      // Φ = dᵀd − L²: Φ_ri = −2dᵀ, Φ_pi = −2dᵀB_i, Φ_rj = 2dᵀ, Φ_pj = 2dᵀB_j,
      // γ = −2dᵀB(ṗ_j)ṗ_j + 2dᵀB(ṗ_i)ṗ_i − 2ḋᵀḋ
      out->clear();
      const Separation<Flex> s = separation<Flex>(data, i, j, terms);
      out->Phi = s.d.squaredNorm() - data.length * data.length;
      if (wants_jacobian(terms)) {
        set_q(&out->Phi_qi, -2.0 * s.d.transpose(), -2.0 * s.d.transpose() * s.si.B);
        set_q(&out->Phi_qj, 2.0 * s.d.transpose(), 2.0 * s.d.transpose() * s.sj.B);
        modal<Flex>(&out->Phi_ai, -2.0 * s.d.transpose(), s.si);
        modal<Flex>(&out->Phi_aj, 2.0 * s.d.transpose(), s.sj);
      }
      if (wants_gamma(terms)) {
        out->gamma = -2.0 * s.d.dot(s.sj.Bdot_pd) + 2.0 * s.d.dot(s.si.Bdot_pd) - 2.0 * s.d_dot.squaredNorm();
      }
      return;
    }
    case PrimitiveType::kAngleDriver:
    case PrimitiveType::kScrew: {
      // ṡ and ċ come from the Jacobian rows below: γ alone costs the full evaluation here.
      if (terms == Terms::kGamma) terms = Terms::kVelocity;
      // s = g_iᵀ f_j, c = f_iᵀ f_j (two DP1 rows), θ = atan2(s, c)   (method.md §3.3, §3.4)
      ConstraintRow rs, rc;
      dot1<Flex>(Axis::g, Axis::f, data, i, j, terms, &rs);
      dot1<Flex>(Axis::f, Axis::f, data, i, j, terms, &rc);
      const double s = rs.Phi, c = rc.Phi;
      double sd = 0, cd = 0;
      if (terms == Terms::kVelocity) {
        sd = rs.Phi_qi.dot((Row7() << i.rd.transpose(), i.pd.transpose()).finished()) +
             rs.Phi_qj.dot((Row7() << j.rd.transpose(), j.pd.transpose()).finished()) + (Flex ? modal_rate(rs, i, j) : 0.0);
        cd = rc.Phi_qi.dot((Row7() << i.rd.transpose(), i.pd.transpose()).finished()) +
             rc.Phi_qj.dot((Row7() << j.rd.transpose(), j.pd.transpose()).finished()) + (Flex ? modal_rate(rc, i, j) : 0.0);
      }
      out->clear();
      if (prim.type == PrimitiveType::kAngleDriver) {
        // Φ = s C − c S, Φ_q = C s_q − S c_q, ν = (sS + cC) θ̇,
        // γ = Cγ_s − Sγ_c + 2(Sṡ + Cċ)θ̇ + (sS + cC)θ̈ + (sC − cS)θ̇²
        const double C = std::cos(data.f), S = std::sin(data.f);
        out->Phi = s * C - c * S;
        if (wants_jacobian(terms)) {
          out->Phi_qi = C * rs.Phi_qi - S * rc.Phi_qi;
          out->Phi_qj = C * rs.Phi_qj - S * rc.Phi_qj;
          if constexpr (Flex) {
            add_combination(&out->Phi_ai, C, rs.Phi_ai, -S, rc.Phi_ai);
            add_combination(&out->Phi_aj, C, rs.Phi_aj, -S, rc.Phi_aj);
          }
        }
        if (terms != Terms::kResidual) out->nu = (s * S + c * C) * data.fdot;
        if (terms == Terms::kVelocity) {
          out->gamma = C * rs.gamma - S * rc.gamma + 2.0 * (S * sd + C * cd) * data.fdot +
                       (s * S + c * C) * data.fddot + (s * C - c * S) * data.fdot * data.fdot;
        }
        return;
      }
      // Screw: Φ = h_iᵀ d_ij − (pitch/2π)(θ + 2πn) − z0,  θ_q = (c s_q − s c_q)/(c² + s²),
      // γ_θ = (cγ_s − sγ_c)/(c²+s²) + 2(cṡ − sċ)(cċ + sṡ)/(c²+s²)²
      const Separation<Flex> sep = separation<Flex>(data, i, j, terms);
      dot2<Flex>(Axis::h, data, sep, i, terms, out);
      const double k = data.pitch / (2.0 * M_PI);
      const double r2 = c * c + s * s;
      const double theta = std::atan2(s, c) + data.theta_turns;
      out->Phi -= k * theta + data.f;
      if (wants_jacobian(terms)) {
        out->Phi_qi -= k * (c * rs.Phi_qi - s * rc.Phi_qi) / r2;
        out->Phi_qj -= k * (c * rs.Phi_qj - s * rc.Phi_qj) / r2;
        if constexpr (Flex) {
          add_combination(&out->Phi_ai, -k * c / r2, rs.Phi_ai, k * s / r2, rc.Phi_ai);
          add_combination(&out->Phi_aj, -k * c / r2, rs.Phi_aj, k * s / r2, rc.Phi_aj);
        }
      }
      if (terms == Terms::kVelocity) {
        const double gamma_theta = (c * rs.gamma - s * rc.gamma) / r2 +
                                   2.0 * (c * sd - s * cd) * (c * cd + s * sd) / (r2 * r2);
        out->gamma -= k * gamma_theta;
      }
      return;
    }
  }
}

}  // namespace

void evaluate_primitive(const Primitive& prim, const PrimitiveData& data, const BodyKin& i,
                        const BodyKin& j, Terms terms, ConstraintRow* out) {
  if (i.num_modes > 0 || j.num_modes > 0) evaluate<true>(prim, data, i, j, terms, out);
  else evaluate<false>(prim, data, i, j, terms, out);
}

}  // namespace gimbal
