#include "solver/kinematics/joint_measures.h"

#include <cmath>

namespace gimbal {

double relative_angle(const Mat3& C_i_local, const Mat3& C_j_local, const BodyKin& i, const BodyKin& j,
                      const AttachmentModes* modes_i, const AttachmentModes* modes_j) {
  const Terms at = Terms::kResidual;
  const Vec3 f_i = body_vector(i, C_i_local.col(0), axis_modes(modes_i, 0), at).a;
  const Vec3 g_i = body_vector(i, C_i_local.col(1), axis_modes(modes_i, 1), at).a;
  const Vec3 f_j = body_vector(j, C_j_local.col(0), axis_modes(modes_j, 0), at).a;
  return std::atan2(g_i.dot(f_j), f_i.dot(f_j));
}

JointMeasures::JointMeasures(const Model& model, const BodyKinematics& bodies)
    : model_(model), bodies_(bodies), angle_ref_(model.joints.size(), 0.0), attachments_(model.joints.size()) {
  for (size_t k = 0; k < model.joints.size(); ++k) {
    const Joint& j = model.joints[k];
    if (j.body_i >= 0)
      attachments_[k][0] = attachment_modes(model.bodies[static_cast<size_t>(j.body_i)], j.frame_i.s_local, j.frame_i.C_local, j.loc);
    if (j.body_j >= 0)
      attachments_[k][1] = attachment_modes(model.bodies[static_cast<size_t>(j.body_j)], j.frame_j.s_local, j.frame_j.C_local, j.loc);
  }
}

double JointMeasures::raw_angle(int joint) const {
  const Joint& j = model_.joints[static_cast<size_t>(joint)];
  return relative_angle(j.frame_i.C_local, j.frame_j.C_local, bodies_[j.body_i], bodies_[j.body_j], modes_i(joint),
                        modes_j(joint));
}

Vec3 JointMeasures::frame_omega(int joint, int side) const {
  const Joint& j = model_.joints[static_cast<size_t>(joint)];
  const int b = side == 0 ? j.body_i : j.body_j;
  Vec3 w = bodies_.omega(b);
  const AttachmentModes* modes = side == 0 ? modes_i(joint) : modes_j(joint);
  if (modes && bodies_[b].num_modes > 0)  // + A Ψ ȧ, the nodal rotation rate (method.md §7.1)
    w += bodies_[b].A * (modes->rotation * Eigen::Map<const VecX>(bodies_[b].ad, bodies_[b].num_modes));
  return w;
}

double JointMeasures::angle(int joint) const {
  const double raw = raw_angle(joint);
  return raw + 2.0 * M_PI * std::round((angle_ref_[static_cast<size_t>(joint)] - raw) / (2.0 * M_PI));
}

Vec3 JointMeasures::axis(int joint) const {
  const Joint& j = model_.joints[static_cast<size_t>(joint)];
  return vector_motion(bodies_[j.body_i], j.frame_i.C_local.col(2), axis_modes(modes_i(joint), 2), false).a;
}

double JointMeasures::angle_rate(int joint) const {
  return axis(joint).dot(frame_omega(joint, 1) - frame_omega(joint, 0));
}

// d = r_j + A_j s'ⱼ − r_i − A_i s'ᵢ,  z = hᵀd,  ż = hᵀḋ + ḣᵀd  (ḣ = ω_i × h on a rigid body i;
// on a flexible body the deformed points and axis and their rates, method.md §7.5)
double JointMeasures::axial(int joint, double* rate) const {
  const Joint& j = model_.joints[static_cast<size_t>(joint)];
  const BodyKin& ki = bodies_[j.body_i];
  const BodyKin& kj = bodies_[j.body_j];
  const bool with_rate = rate != nullptr;
  const VectorMotion h = vector_motion(ki, j.frame_i.C_local.col(2), axis_modes(modes_i(joint), 2), with_rate);
  const VectorMotion si = vector_motion(ki, j.frame_i.s_local, point_modes(modes_i(joint)), with_rate);
  const VectorMotion sj = vector_motion(kj, j.frame_j.s_local, point_modes(modes_j(joint)), with_rate);
  const Vec3 d = kj.r + sj.a - ki.r - si.a;
  if (rate) *rate = h.a.dot(kj.rd + sj.a_dot - ki.rd - si.a_dot) + h.a_dot.dot(d);
  return h.a.dot(d);
}

void JointMeasures::initialize() {
  for (size_t j = 0; j < angle_ref_.size(); ++j) angle_ref_[j] = raw_angle(static_cast<int>(j));
}

void JointMeasures::accept() {
  for (size_t j = 0; j < angle_ref_.size(); ++j) angle_ref_[j] = angle(static_cast<int>(j));
}

}  // namespace gimbal
