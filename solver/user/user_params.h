#pragma once
// A user element as the scene reader read it (docs/user_elements.md): its type from a registry,
// the values of its declared parameters, checked against the declaration like built-in keys, and
// what its configure() declared (states, expressions of its own). Constant once loaded.
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "solver/expr/expression.h"
#include "solver/forces/force_kinds.h"
#include "solver/model/model.h"
#include "solver/user/registry.h"

namespace gimbal {

// One parameter's value: the field its type uses (number also holds integers and booleans; index
// is a body, joint or table index; vec is a vec3 or a point's body coordinates).
struct UserValue {
  bool given = false;
  double number = 0;
  std::string text;
  Vec3 vec = Vec3::Zero();
  int index = -1;
  Expr expr;  // expression
};

struct UserElementParams : ForceParams {
  const UserElementType* type = nullptr;  // lives in its registry (never unloaded)
  std::string name;                        // the element's name in the scene
  std::string library;                     // as written ("" in-process)
  std::vector<UserValue> values;           // one per type->params
  std::vector<Expr> compiled;              // Setup::compile(), in call order (constants folded)
  std::vector<std::string> compiled_text;  // the same, as the element wrote them
  std::vector<ElementState> states;        // Setup::add_state(), in call order
  SourceLoc loc;
};

// Reads the `parameters:` map of an element of `type` (params may be undefined: none given) into
// values, one per declared parameter, defaults filled in. Every problem is reported at its node
// (the element's map `at` for a missing one); false when there was any. nodes: where each was
// written (undefined when not given), for the element's own messages.
bool read_user_parameters(ForceParseContext& ctx, const YAML::Node& params, const YAML::Node& at,
                          const UserElementType& type, const std::string& what, std::vector<UserValue>* values,
                          std::vector<YAML::Node>* nodes);

}  // namespace gimbal
