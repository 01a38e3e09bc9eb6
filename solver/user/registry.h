#pragma once
// Gimbal's side of the user-element registry (gimbal_user.h, docs/user_elements.md): the element
// types a library (or the program itself) registered, copied out of the plain structs of the
// interface and checked. One registry per loaded library, and one in-process registry for
// elements compiled into the program that links Gimbal (tests, embedding programs).
#include <deque>
#include <utility>
#include <string>
#include <vector>

#include "common/math/types.h"
#include "solver/user/gimbal_user.h"

namespace gimbal {

// One declared parameter (a user::ParamSpec, its strings copied).
struct UserParam {
  std::string key;
  user::ParamType type = user::ParamType::kNumber;
  bool required = true;
  double default_number = 0;
  std::string default_text;
  Vec3 default_vec = Vec3::Zero();
  double min = 0, max = 0;
  bool min_open = false, max_open = false, unit = false;
  std::string on_body;               // point: the key of its body parameter
  std::vector<std::string> choices;  // string: allowed values (empty: any)
  int table_args = 1;
  std::string doc;

  // What a value must be, for messages: "a number > 0", "the name of a body", ...
  std::string expected() const;
  // "" when x is in the range, else why not ("must be > 0").
  std::string range_problem(double x) const;
};

struct UserElementType {
  std::string name;
  user::Role role = user::Role::kForce;
  std::string doc;
  std::vector<UserParam> params;
  user::Element* (*create)() = nullptr;
  std::string library;  // the library's path; "" for the in-process registry

  int param_index(const std::string& key) const;  // -1 when undeclared
  std::vector<std::string> param_keys() const;
};

const char* role_word(user::Role role);  // "force element" | "state-equation element"

class UserRegistry final : public user::Registry {
 public:
  explicit UserRegistry(std::string library = "") : library_(std::move(library)) {}

  // Copies and checks a declaration; a bad one is not registered but kept in problems().
  void add(const user::ElementType& type) override;

  const UserElementType* find(const std::string& name) const;  // null when not registered
  std::vector<std::string> names() const;
  const std::vector<std::string>& problems() const { return problems_; }
  const std::string& library() const { return library_; }

 private:
  std::string check(const UserElementType& t) const;  // "" or the problem

  std::string library_;
  std::deque<UserElementType> types_;  // stable addresses: parsed scenes point at them
  std::vector<std::string> problems_;
};

// Element types compiled into this program: register them (e.g. at the start of main) before
// reading a scene that names them without a `library:`.
UserRegistry& in_process_user_elements();

// Runs a registration function (the body a GIMBAL_USER_ELEMENTS block would have) against the
// in-process registry; returns the problems it caused (empty when all went well).
std::vector<std::string> register_user_elements(void (*registration)(user::Registry&));

}  // namespace gimbal
