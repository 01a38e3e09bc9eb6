// A library whose declarations Gimbal refuses (plugin_test): an element registered twice and a
// default outside its own range. The whole library is refused, naming each problem.
#include "solver/user/gimbal_user.h"

namespace {

namespace u = gimbal::user;

class Nothing : public u::Element {
 public:
  void configure(u::Setup&) override {}
};

}  // namespace

GIMBAL_USER_ELEMENTS(registry) {
  using P = u::ParamSpec;
  u::add_element<Nothing>(registry, "twice", u::Role::kForce, "", {});
  u::add_element<Nothing>(registry, "twice", u::Role::kForce, "", {});
  u::add_element<Nothing>(registry, "ranged", u::Role::kForce, "", {P::number("tau", -1.0).positive()});
}
