#pragma once
// Friction of a revolute, translational or cylindrical joint from its reaction (docs/scene_format.md,
// "Joint friction"; docs/method.md §6.6): Coulomb with a smooth stiction
// regularization, a viscous part and an optional Stribeck curve (models/friction.h), its normal
// load from the joint's reaction force and couple of the last acceleration solve, after Adams'
// joint-friction inputs.
#include "solver/forces/force_kinds.h"
#include "solver/models/friction.h"

namespace gimbal {

enum class FrictionJoint { kRevolute, kTranslational, kCylindrical };

struct JointFrictionParams : ForceParams {
  int joint = -1;
  FrictionJoint type = FrictionJoint::kRevolute;
  int body_i = kGround, body_j = kGround;
  Vec3 point_j_local = Vec3::Zero();  // body2's joint point (where a sliding friction force acts)
  models::FrictionLaw law;
  models::JointFrictionGeometry geometry;
};

const ForceKind& joint_friction_kind();

// Reads a friction law and the joint geometry from a map (the keys of joint_friction_keys());
// `type` decides which arms apply. Shared by the force kind and a joint's `friction:` key.
void read_joint_friction(SceneReader& r, const YAML::Node& n, const std::string& what, const Joint& joint,
                         JointFrictionParams* p);
const std::vector<std::string>& joint_friction_keys();

}  // namespace gimbal
