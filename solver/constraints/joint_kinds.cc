#include "solver/constraints/joint_kinds.h"

namespace gimbal {

// The one list of joint kinds. f, g, h are the unit axes of a joint frame (h = joint axis); the
// first axis of dot1 is body i's (body1), the second body j's (body2). Rows of Φ are the sum of the
// primitives' rows; joint_kinds_test checks 6 − dof == rows for every kind. A `drive:` adds one
// driver row (angle about h, or translation along h) to the kinds flagged drivable.
const std::vector<JointKindInfo>& joint_kinds() {
  using P = Primitive;
  using A = Axis;
  // clang-format off
  static const std::vector<JointKindInfo> kinds = {
      // name           dof  primitives                                             angle  trans  2axes  2pts
      {"spherical",     3, {P::spherical()},                                         false, false, false, false},
      {"revolute",      1, {P::spherical(), P::dot1(A::f, A::h), P::dot1(A::g, A::h)}, true, false, false, false},
      {"universal",     2, {P::spherical(), P::dot1(A::h, A::h)},                    false, false, true,  false},
      {"cylindrical",   2, {P::dot1(A::f, A::h), P::dot1(A::g, A::h), P::dot2(A::f), P::dot2(A::g)},
                                                                                     false, true,  false, false},
      {"translational", 1, {P::dot1(A::f, A::h), P::dot1(A::g, A::h), P::dot2(A::f), P::dot2(A::g),
                            P::dot1(A::f, A::g)},                                     false, true,  false, false},
      {"fixed",         0, {P::spherical(), P::dot1(A::f, A::h), P::dot1(A::g, A::h), P::dot1(A::f, A::g)},
                                                                                     false, false, false, false},
      {"screw",         1, {P::dot1(A::f, A::h), P::dot1(A::g, A::h), P::dot2(A::f), P::dot2(A::g),
                            P::screw()},                                              false, false, false, false},
      {"distance",      5, {P::distance()},                                          false, false, false, true},
  };
  // clang-format on
  return kinds;
}

int find_joint_kind(const std::string& name) {
  const auto& kinds = joint_kinds();
  for (size_t k = 0; k < kinds.size(); ++k)
    if (kinds[k].name == name) return static_cast<int>(k);
  return -1;
}

std::vector<std::string> joint_kind_names() {
  std::vector<std::string> names;
  for (const auto& k : joint_kinds()) names.push_back(k.name);
  return names;
}

}  // namespace gimbal
