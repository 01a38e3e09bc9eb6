#include "solver/assemble/system_measures.h"

#include "solver/kinematics/point_kinematics.h"

namespace gimbal {

double SystemMeasures::measure_of(const MeasureRef& m) const {
  if (m.kind == MeasureKind::kElement) return forces_.quantity(m.index, m.sub, env_);
  if (m.kind >= MeasureKind::kPointX) return point_measure(m);
  return measure(m.kind, m.index);
}

// px(body, point, frame) ...: docs/scene_format.md, "Point measures"; kinematics/point_kinematics.h.
double SystemMeasures::point_measure(const MeasureRef& m) const {
  const auto motion = [&](int b) {
    Vec3 r_dd = Vec3::Zero();
    Vec4 p_dd = Vec4::Zero();
    if (b >= 0 && qdd_last_.size() == layout_.num_coords()) {
      r_dd = qdd_last_.segment<3>(layout_.body(b).r());
      p_dd = qdd_last_.segment<4>(layout_.body(b).p());
    }
    return body_motion(bodies_[b], r_dd, p_dd);
  };
  const Body& body = model_.bodies[static_cast<size_t>(m.index)];
  PointMotion P = point_motion(motion(m.index), body.points_local[static_cast<size_t>(m.sub)].second);
  if (m.frame >= 0) P = seen_from(P, motion(m.frame));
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
