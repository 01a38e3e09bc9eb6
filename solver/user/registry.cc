#include "solver/user/registry.h"

#include <cctype>
#include <cmath>
#include <cstdio>

namespace gimbal {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::vector<std::string> split_choices(const char* text) {
  std::vector<std::string> out;
  std::string cur;
  for (const char* c = text; c && *c; ++c) {
    if (*c == '|') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += *c;
    }
  }
  if (!cur.empty() || !out.empty()) out.push_back(cur);
  return out;
}

const char* str(const char* s) { return s ? s : ""; }

bool identifier(const std::string& s, bool dash) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || (dash && c == '-'))) return false;
  return true;
}

UserParam copy(const user::ParamSpec& s) {
  UserParam p;
  p.key = str(s.key);
  p.type = s.type;
  p.required = s.required;
  p.default_number = s.default_number;
  p.default_text = str(s.default_text);
  p.default_vec = Vec3(s.default_vec.x, s.default_vec.y, s.default_vec.z);
  p.min = s.min;
  p.max = s.max;
  p.min_open = s.min_open;
  p.max_open = s.max_open;
  p.unit = s.unit;
  p.on_body = str(s.on_body);
  p.choices = split_choices(s.choices);
  p.table_args = s.table_args;
  p.doc = str(s.doc);
  return p;
}

}  // namespace

std::string UserParam::range_problem(double x) const {
  const bool low = min_open ? !(x > min) : !(x >= min);
  const bool high = max_open ? !(x < max) : !(x <= max);
  if (!low && !high) return "";
  const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
  if (has_min && has_max)
    return "must be in " + std::string(min_open ? "(" : "[") + num(min) + ", " + num(max) + (max_open ? ")" : "]");
  if (has_min) return std::string("must be ") + (min_open ? "> " : ">= ") + num(min);
  return std::string("must be ") + (max_open ? "< " : "<= ") + num(max);
}

std::string UserParam::expected() const {
  using T = user::ParamType;
  switch (type) {
    case T::kNumber: case T::kInteger: {
      std::string s = type == T::kNumber ? "a number" : "a whole number";
      const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
      if (has_min && has_max)
        s += " in " + std::string(min_open ? "(" : "[") + num(min) + ", " + num(max) + (max_open ? ")" : "]");
      else if (has_min) s += std::string(min_open ? " > " : " >= ") + num(min);
      else if (has_max) s += std::string(max_open ? " < " : " <= ") + num(max);
      return s;
    }
    case T::kBoolean: return "true or false";
    case T::kString: {
      if (choices.empty()) return "a string";
      std::string s = "one of";
      for (size_t k = 0; k < choices.size(); ++k) s += (k ? ", " : " ") + choices[k];
      return s;
    }
    case T::kVec3: return unit ? "a direction [x, y, z]" : "a vector [x, y, z]";
    case T::kBody: return "the name of a body";
    case T::kPoint: return "a point of body '" + on_body + "' ([x, y, z] or a point's name)";
    case T::kJoint: return "the name of a joint";
    case T::kTable: return table_args == 2 ? "the name of a grid table" : "the name of a curve table";
    case T::kExpression: return "a number or an expression";
  }
  return "";
}

int UserElementType::param_index(const std::string& key) const {
  for (size_t k = 0; k < params.size(); ++k)
    if (params[k].key == key) return static_cast<int>(k);
  return -1;
}

std::vector<std::string> UserElementType::param_keys() const {
  std::vector<std::string> keys;
  for (const auto& p : params) keys.push_back(p.key);
  return keys;
}

const char* role_word(user::Role role) {
  return role == user::Role::kForce ? "force element" : "state-equation element";
}

std::string UserRegistry::check(const UserElementType& t) const {
  using T = user::ParamType;
  if (!identifier(t.name, true)) return "element name '" + t.name + "' is not a name (letters, digits, _ and -)";
  if (find(t.name)) return "element '" + t.name + "' is registered twice";
  if (!t.create) return "element '" + t.name + "' has no create function";
  if (t.role != user::Role::kForce && t.role != user::Role::kStateEquation)
    return "element '" + t.name + "' has an unknown role";
  for (size_t k = 0; k < t.params.size(); ++k) {
    const UserParam& p = t.params[k];
    const std::string what = "element '" + t.name + "' parameter '" + p.key + "': ";
    if (!identifier(p.key, false)) return what + "the key is not an identifier (letters, digits, _)";
    for (size_t j = 0; j < k; ++j)
      if (t.params[j].key == p.key) return what + "declared twice";
    if (static_cast<int>(p.type) < 0 || static_cast<int>(p.type) > static_cast<int>(T::kExpression))
      return what + "unknown parameter type";
    if ((p.type == T::kNumber || p.type == T::kInteger) && !p.required) {
      const std::string why = p.range_problem(p.default_number);
      if (!why.empty()) return what + "the default " + num(p.default_number) + " " + why;
    }
    if (p.type == T::kInteger && !p.required && p.default_number != std::floor(p.default_number))
      return what + "the default is not a whole number";
    if (p.type == T::kString && !p.required && !p.choices.empty()) {
      bool ok = false;
      for (const auto& c : p.choices) ok = ok || c == p.default_text;
      if (!ok) return what + "the default '" + p.default_text + "' is not one of its choices";
    }
    if (p.type == T::kVec3 && p.unit && !p.required && p.default_vec.norm() < 1e-12)
      return what + "the default direction has zero length";
    if (p.type == T::kPoint) {
      const int b = t.param_index(p.on_body);
      if (b < 0 || b >= static_cast<int>(k) || t.params[static_cast<size_t>(b)].type != T::kBody)
        return what + "on_body '" + p.on_body + "' must name a body parameter declared before it";
    }
    if (p.type == T::kTable && p.table_args != 1 && p.table_args != 2)
      return what + "table_args must be 1 (a curve) or 2 (a grid)";
  }
  return "";
}

void UserRegistry::add(const user::ElementType& type) {
  UserElementType t;
  t.name = str(type.name);
  t.role = type.role;
  t.doc = str(type.doc);
  t.create = type.create;
  t.library = library_;
  for (int k = 0; k < type.num_params && type.params; ++k) t.params.push_back(copy(type.params[k]));
  const std::string problem = check(t);
  if (!problem.empty()) {
    problems_.push_back(problem);
    return;
  }
  types_.push_back(std::move(t));
}

const UserElementType* UserRegistry::find(const std::string& name) const {
  for (const auto& t : types_)
    if (t.name == name) return &t;
  return nullptr;
}

std::vector<std::string> UserRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& t : types_) out.push_back(t.name);
  return out;
}

UserRegistry& in_process_user_elements() {
  static UserRegistry registry;
  return registry;
}

std::vector<std::string> register_user_elements(void (*registration)(user::Registry&)) {
  UserRegistry& r = in_process_user_elements();
  const size_t before = r.problems().size();
  registration(r);
  return std::vector<std::string>(r.problems().begin() + static_cast<long>(before), r.problems().end());
}

}  // namespace gimbal
