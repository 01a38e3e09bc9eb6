#include "solver/user/user_setup.h"

#include <cctype>
#include <cmath>

namespace gimbal {

namespace {

const char* type_word(user::ParamType t) {
  using T = user::ParamType;
  switch (t) {
    case T::kNumber: return "number";
    case T::kInteger: return "integer";
    case T::kBoolean: return "boolean";
    case T::kString: return "string";
    case T::kVec3: return "vec3";
    case T::kBody: return "body";
    case T::kPoint: return "point";
    case T::kJoint: return "joint";
    case T::kTable: return "table";
    case T::kExpression: return "expression";
  }
  return "?";
}

bool identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

}  // namespace

const UserValue* UserSetup::value(const char* key, std::initializer_list<user::ParamType> types) const {
  const std::string k = key ? key : "";
  const int index = type_.param_index(k);
  if (index < 0) {
    problems_.push_back({-1, "configure() reads parameter '" + k + "', which element '" + type_.name +
                                 "' does not declare"});
    return nullptr;
  }
  const UserParam& p = type_.params[static_cast<size_t>(index)];
  for (const auto t : types)
    if (t == p.type) return &values_[static_cast<size_t>(index)];
  problems_.push_back({-1, "configure() reads parameter '" + k + "' as a " + type_word(*types.begin()) +
                               ", but element '" + type_.name + "' declares it as a " + type_word(p.type)});
  return nullptr;
}

bool UserSetup::given(const char* key) const {
  const int index = type_.param_index(key ? key : "");
  return index >= 0 && values_[static_cast<size_t>(index)].given;
}

double UserSetup::number(const char* key) const {
  const UserValue* v = value(key, {user::ParamType::kNumber, user::ParamType::kInteger});
  return v ? v->number : 0.0;
}

int UserSetup::integer(const char* key) const {
  const UserValue* v = value(key, {user::ParamType::kInteger});
  return v ? static_cast<int>(v->number) : 0;
}

bool UserSetup::boolean(const char* key) const {
  const UserValue* v = value(key, {user::ParamType::kBoolean});
  return v && v->number != 0;
}

const char* UserSetup::string(const char* key) const {
  const UserValue* v = value(key, {user::ParamType::kString});
  return v ? v->text.c_str() : "";
}

user::Vec3 UserSetup::vec3(const char* key) const {
  const UserValue* v = value(key, {user::ParamType::kVec3});
  return v ? user::Vec3{v->vec.x(), v->vec.y(), v->vec.z()} : user::Vec3{};
}

user::Body UserSetup::body(const char* key) const {
  const UserValue* v = value(key, {user::ParamType::kBody});
  return user::Body{v ? v->index : kGround};
}

user::Point UserSetup::point(const char* key) const {
  const UserValue* v = value(key, {user::ParamType::kPoint});
  if (!v) return user::Point{};
  return user::Point{user::Body{v->index}, user::Vec3{v->vec.x(), v->vec.y(), v->vec.z()}};
}

user::Joint UserSetup::joint(const char* key) const {
  const UserValue* v = value(key, {user::ParamType::kJoint});
  return user::Joint{v ? v->index : -1};
}

user::Table UserSetup::table(const char* key) const {
  const UserValue* v = value(key, {user::ParamType::kTable});
  return user::Table{v ? v->index : -1};
}

// An expression parameter's handle is its parameter index; compile()'s follow the parameters.
user::Expression UserSetup::expression(const char* key) const {
  const UserValue* v = value(key, {user::ParamType::kExpression});
  return user::Expression{v ? static_cast<int>(v - values_.data()) : -1};
}

user::Expression UserSetup::compile(const char* text) {
  compiled_.push_back(text ? text : "");
  return user::Expression{static_cast<int>(values_.size() + compiled_.size() - 1)};
}

void UserSetup::add_state(const char* name, double initial) {
  const std::string n = name ? name : "";
  if (!identifier(n)) {
    problems_.push_back({-1, "configure() declares a state named '" + n + "': a state name is an identifier "
                                                                           "(letters, digits, _)"});
    return;
  }
  for (const auto& s : states_)
    if (s.name == n) {
      problems_.push_back({-1, "configure() declares the state '" + n + "' twice"});
      return;
    }
  if (!std::isfinite(initial)) problems_.push_back({-1, "configure() gives state '" + n + "' a non-finite initial value"});
  states_.push_back({n, initial});
}

void UserSetup::error(const char* key, const char* message) {
  const std::string k = key ? key : "";
  problems_.push_back({k.empty() ? -1 : type_.param_index(k), message ? message : ""});
}

}  // namespace gimbal
