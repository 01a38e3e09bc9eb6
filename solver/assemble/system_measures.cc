#include "solver/assemble/system_measures.h"

#include "solver/kinematics/point_kinematics.h"
#include "solver/model/attachment.h"

namespace gimbal {

double SystemMeasures::measure_of(const MeasureRef& m) const {
  if (m.kind == MeasureKind::kElement) return forces_.quantity(m.index, m.sub, env_);
  if (m.kind >= MeasureKind::kPointX) return point_measure(m);
  return measure(m.kind, m.index);
}

SystemMeasures::SystemMeasures(const Model& model, const CoordinateLayout& layout, const BodyKinematics& bodies,
                               const JointMeasures& joints, const ConstraintEquations& constraints,
                               const ForceSet& forces, const ForceEnv& env, const VecX& c)
    : model_(model), layout_(layout), bodies_(bodies), joints_(joints), constraints_(constraints), forces_(forces),
      env_(env), c_(c), point_modes_(model.bodies.size()) {
  // The reader put a flexible body's named points on its nodes or beams (scene_flexible.cc).
  for (size_t b = 0; b < model.bodies.size(); ++b)
    for (const auto& [name, s] : model.bodies[b].points_local)
      point_modes_[b].push_back(attachment_modes(model.bodies[b], s, Mat3::Identity(), SourceLoc()));
}

// Named point k of body b in global axes. On a flexible body it moves with the deformation
// s̄ = s̄₀ + Φ a (docs/method.md §7.5): with u = A Φ ȧ,
//   r_P = r + A s̄,   ṙ_P = ṙ + ω × A s̄ + u,   r̈_P = r̈ + α × A s̄ + ω × (ω × A s̄) + 2 ω × u + A Φ ä.
PointMotion SystemMeasures::point_of(int b, int k) const {
  const bool have_qdd = qdd_last_.size() == layout_.num_coords();
  const BodyBlock& block = layout_.body(b);
  const BodyKin& kin = bodies_[b];
  const FrameMotion frame = body_motion(kin, have_qdd ? Vec3(qdd_last_.segment<3>(block.r())) : Vec3::Zero(),
                                        have_qdd ? Vec4(qdd_last_.segment<4>(block.p())) : Vec4::Zero());
  const Vec3& s0 = model_.bodies[static_cast<size_t>(b)].points_local[static_cast<size_t>(k)].second;
  const AttachmentModes* modes = point_modes_[static_cast<size_t>(b)][static_cast<size_t>(k)].get();
  if (modes == nullptr || kin.num_modes == 0) return point_motion(frame, s0);
  const Mat3X& Phi = modes->point;
  const Vec3 s_bar = s0 + Phi * Eigen::Map<const VecX>(kin.a, kin.num_modes);
  PointMotion P = point_motion(frame, s_bar);
  const Vec3 u = kin.A * (Phi * Eigen::Map<const VecX>(kin.ad, kin.num_modes));
  P.v += u;
  P.a += 2.0 * frame.omega.cross(u);
  if (have_qdd) P.a += kin.A * (Phi * qdd_last_.segment(block.modal(), kin.num_modes));
  return P;
}

// px(body, point, frame) ...: docs/scene_format.md, "Point measures"; kinematics/point_kinematics.h.
double SystemMeasures::point_measure(const MeasureRef& m) const {
  PointMotion P = point_of(m.index, m.sub);
  if (m.frame >= 0) {
    Vec3 r_dd = Vec3::Zero();
    Vec4 p_dd = Vec4::Zero();
    if (qdd_last_.size() == layout_.num_coords()) {
      r_dd = qdd_last_.segment<3>(layout_.body(m.frame).r());
      p_dd = qdd_last_.segment<4>(layout_.body(m.frame).p());
    }
    P = seen_from(P, body_motion(bodies_[m.frame], r_dd, p_dd));
  }
  const int k = static_cast<int>(m.kind) - static_cast<int>(MeasureKind::kPointX);
  const Vec3& v = k < 3 ? P.r : k < 6 ? P.v : P.a;
  return v[k % 3];
}

double SystemMeasures::measure(MeasureKind kind, int index) const {
  switch (kind) {
    case MeasureKind::kBodyX: return bodies_[index].r.x();
    case MeasureKind::kBodyY: return bodies_[index].r.y();
    case MeasureKind::kBodyZ: return bodies_[index].r.z();
    case MeasureKind::kBodyVX: return bodies_[index].rd.x();
    case MeasureKind::kBodyVY: return bodies_[index].rd.y();
    case MeasureKind::kBodyVZ: return bodies_[index].rd.z();
    case MeasureKind::kBodyWX: return bodies_.omega(index).x();
    case MeasureKind::kBodyWY: return bodies_.omega(index).y();
    case MeasureKind::kBodyWZ: return bodies_.omega(index).z();
    case MeasureKind::kJointAngle: return joints_.angle(index);
    case MeasureKind::kJointRate: return joints_.angle_rate(index);
    case MeasureKind::kJointPosition: return joints_.axial(index, nullptr);
    case MeasureKind::kJointVelocity: {
      double rate = 0;
      joints_.axial(index, &rate);
      return rate;
    }
    case MeasureKind::kJointFX: case MeasureKind::kJointFY: case MeasureKind::kJointFZ:
    case MeasureKind::kJointTX: case MeasureKind::kJointTY: case MeasureKind::kJointTZ: {
      if (!reactions_valid_) {
        constraints_.reactions(lambda_last_, bodies_, &reactions_);
        reactions_valid_ = true;
      }
      const Reaction& r = reactions_[static_cast<size_t>(index)];
      const int c = static_cast<int>(kind) - static_cast<int>(MeasureKind::kJointFX);
      return c < 3 ? r.force[c] : r.torque[c - 3];
    }
    case MeasureKind::kSpringLength: case MeasureKind::kSpringRate: return forces_.measure(index, kind, env_);
    case MeasureKind::kState: return c_[index];
    default: return measure_of(MeasureRef{kind, index, 0, -1});
  }
  return 0;
}

}  // namespace gimbal
