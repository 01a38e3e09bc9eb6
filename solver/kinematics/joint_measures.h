#pragma once
// Relative coordinates of the model's joints at the current body kinematics: the rotation angle
// about the joint axis h_i (unwrapped through full turns against the last accepted value,
// docs/method.md §3.4), its rate, and the translation along h_i with its rate. Read by system
// measures (angle(joint), ...), torsional elements, screws and outputs.
#include <array>
#include <memory>
#include <vector>

#include "common/math/types.h"
#include "solver/kinematics/body_kinematics.h"
#include "solver/kinematics/marker.h"
#include "solver/model/model.h"

namespace gimbal {

// Relative rotation angle θ_ij about the joint axis, in (−π, π]: s = g_iᵀ f_j, c = f_iᵀ f_j,
// θ = atan2(s, c) (method.md §3.4). modes_i/j: how the joint frames move on flexible bodies.
double relative_angle(const Mat3& C_i_local, const Mat3& C_j_local, const BodyKin& i, const BodyKin& j,
                      const AttachmentModes* modes_i = nullptr, const AttachmentModes* modes_j = nullptr);

class JointMeasures {
 public:
  JointMeasures(const Model& model, const BodyKinematics& bodies);

  // How joint k's frames move with the modal coordinates of a flexible body1 / body2 (null: rigid).
  const AttachmentModes* modes_i(int joint) const { return attachments_[static_cast<size_t>(joint)][0].get(); }
  const AttachmentModes* modes_j(int joint) const { return attachments_[static_cast<size_t>(joint)][1].get(); }

  double angle(int joint) const;          // θ, unwrapped about the last accepted value
  double angle_rate(int joint) const;     // θ̇ = h_iᵀ(ω_j − ω_i)
  double axial(int joint, double* rate = nullptr) const;  // h_iᵀ d_ij and its rate
  Vec3 axis(int joint) const;             // h_i, global
  // The reference the angle is unwrapped about: last accepted unwrapped angle (2π n of screws).
  double reference(int joint) const { return angle_ref_[static_cast<size_t>(joint)]; }

  // At the assembled initial state: θ references from the raw angles.
  void initialize();
  // At accepted states: the references follow the unwrapped angles (a multistep integrator
  // evaluates trial states it may reject, so only accepted ones move them).
  void accept();

 private:
  double raw_angle(int joint) const;
  // The angular velocity of joint k's frame on body b (side 0: body1): the body's, plus the nodal
  // rotation rate A Ψ ȧ on a flexible body.
  Vec3 frame_omega(int joint, int side) const;
  const Model& model_;
  const BodyKinematics& bodies_;
  std::vector<double> angle_ref_;
  std::vector<std::array<std::shared_ptr<const AttachmentModes>, 2>> attachments_;
};

}  // namespace gimbal
