// A library of user elements that misbehave, for plugin_test: one throws from loads() across the
// library boundary once t > `after`, one returns a NaN rate; and a declaration Gimbal refuses
// lives in bad_declarations.cc.
#include <cmath>
#include <stdexcept>

#include "solver/user/gimbal_user.h"

namespace {

namespace u = gimbal::user;

class ThrowsAfter : public u::Element {
 public:
  void configure(u::Setup& s) override {
    at_ = s.point("point");
    after_ = s.number("after");
  }
  void loads(const u::Context& ctx, u::Loads& out) override {
    if (ctx.time() > after_) throw std::out_of_range("the wheel left the road table");
    out.force(at_, {0, 0, 1});
  }

 private:
  u::Point at_;
  double after_ = 0;
};

class NanRate : public u::Element {
 public:
  void configure(u::Setup& s) override {
    after_ = s.number("after");
    s.add_state("x", 0);
  }
  void rates(const u::Context& ctx, double* c_dot) const override {
    c_dot[0] = ctx.time() > after_ ? std::sqrt(-ctx.time()) : 1.0;
  }

 private:
  double after_ = 0;
};

}  // namespace

GIMBAL_USER_ELEMENTS(registry) {
  using P = u::ParamSpec;
  u::add_element<ThrowsAfter>(registry, "throws_after", u::Role::kForce, "throws from loads() after a time",
                              {P::body("body"), P::point("point", "body", {0, 0, 0}), P::number("after")});
  u::add_element<NanRate>(registry, "nan_rate", u::Role::kStateEquation, "a NaN rate after a time",
                          {P::number("after")});
}
