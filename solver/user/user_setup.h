#pragma once
// The user::Setup an element's configure() reads (gimbal_user.h): its checked parameter values as
// handles and numbers, and a record of what it declared (states, expressions of its own) and of
// the problems it reported. The same class serves the scene reader (which turns the problems into
// file:line:col errors) and each system compiled from the scene (which checks the element
// declares the same again).
#include <initializer_list>
#include <string>
#include <vector>

#include "solver/model/model.h"
#include "solver/user/registry.h"
#include "solver/user/user_params.h"

namespace gimbal {

class UserSetup final : public user::Setup {
 public:
  UserSetup(const UserElementType& type, const std::string& name, const std::vector<UserValue>& values)
      : type_(type), name_(name), values_(values) {}

  const char* name() const override { return name_.c_str(); }
  bool given(const char* key) const override;
  double number(const char* key) const override;
  int integer(const char* key) const override;
  bool boolean(const char* key) const override;
  const char* string(const char* key) const override;
  user::Vec3 vec3(const char* key) const override;
  user::Body body(const char* key) const override;
  user::Point point(const char* key) const override;
  user::Joint joint(const char* key) const override;
  user::Table table(const char* key) const override;
  user::Expression expression(const char* key) const override;
  user::Expression compile(const char* text) override;
  void add_state(const char* name, double initial) override;
  void error(const char* key, const char* message) override;

  // What configure() declared and reported. A problem's param is the index of the parameter it is
  // about, or -1 for the element as a whole.
  struct Problem {
    int param;
    std::string message;
  };
  const std::vector<ElementState>& states() const { return states_; }
  const std::vector<std::string>& compiled() const { return compiled_; }
  const std::vector<Problem>& problems() const { return problems_; }

 private:
  // The value of key, which must be declared with one of the types given; null (reported) if not.
  const UserValue* value(const char* key, std::initializer_list<user::ParamType> types) const;

  const UserElementType& type_;
  const std::string& name_;
  const std::vector<UserValue>& values_;
  std::vector<ElementState> states_;
  std::vector<std::string> compiled_;
  mutable std::vector<Problem> problems_;
};

}  // namespace gimbal
