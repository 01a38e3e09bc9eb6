#pragma once
// The `user` force kind: a force element written in C++ by a user, looked up by name in the
// in-process registry or in the library the scene names (docs/user_elements.md), its parameters
// checked against the element's declaration. The same reader serves user state-equation elements
// of the `states:` list, which are compiled like force elements that apply no loads.
#include <memory>
#include <string>

#include <yaml-cpp/yaml.h>

#include "solver/forces/force_kinds.h"
#include "solver/user/gimbal_user.h"

namespace gimbal {

const ForceKind& user_element_kind();  // "user"

// Reads a user element's keys (element, library, parameters) at n: a force element of `forces:`
// (role kForce) or a state-equation element of `states:` (kStateEquation). Problems are reported;
// the result is never null (its type is null when the element could not be found).
std::shared_ptr<ForceParams> parse_user_element(ForceParseContext& ctx, const YAML::Node& n,
                                                const std::string& what, user::Role role);

}  // namespace gimbal
