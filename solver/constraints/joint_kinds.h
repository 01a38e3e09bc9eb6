#pragma once
// THE table of joint kinds. A joint kind is a composition of primitive constraints
// (primitives.h); adding a kind that composes existing primitives is one row in joint_kinds.cc.
#include <string>
#include <vector>

#include "solver/constraints/primitives.h"

namespace gimbal {

struct JointKindInfo {
  std::string name;          // as scene files spell it
  int dof;                   // relative degrees of freedom it leaves
  std::vector<Primitive> primitives;
  bool drivable_angle;       // drive: is a rotation about h (rad)
  bool drivable_translation; // drive: is a translation along h (m)
  bool two_axes;             // universal: axis1 on body1, axis2 on body2
  bool two_points;           // distance: point1 and point2 are distinct
};

const std::vector<JointKindInfo>& joint_kinds();
int find_joint_kind(const std::string& name);  // -1 when unknown
std::vector<std::string> joint_kind_names();

}  // namespace gimbal
