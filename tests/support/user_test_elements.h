#pragma once
// User elements compiled into test programs (the in-process registry, solver/user/registry.h),
// written against the public header only, as a user would:
//   test_spring   a linear spring-damper between two body points: f = k (ℓ − ℓ₀) + c ℓ̇ along the
//                 line P→Q, the law of the built-in spring-damper ([P84] eq. 22)
//   test_lag      a state-equation element: ẏ = (u(t) − y)/τ
//   test_failing  a force element that fails at t > after: a NaN force or an exception
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "solver/user/gimbal_user.h"
#include "solver/user/registry.h"

namespace gimbal::test {

namespace u = gimbal::user;

class TestSpring : public u::Element {
 public:
  void configure(u::Setup& s) override {
    P_ = s.point("point1");
    Q_ = s.point("point2");
    k_ = s.number("stiffness");
    c_ = s.number("damping");
    l0_ = s.number("free_length");
    free_length_given_ = s.given("free_length");
    if (P_.body.index == Q_.body.index) s.error("body2", "body1 and body2 are the same body");
  }
  void initialize(const u::Context& ctx) override {  // ℓ₀ not given: the assembled length at t = 0
    if (!free_length_given_) l0_ = u::norm(ctx.point(Q_).r - ctx.point(P_).r);
  }
  void loads(const u::Context& ctx, u::Loads& out) override {
    const u::PointState P = ctx.point(P_), Q = ctx.point(Q_);
    const u::Vec3 d = Q.r - P.r;
    const double l = u::norm(d);
    const u::Vec3 e = d / l;
    const double f = k_ * (l - l0_) + c_ * u::dot(e, Q.v - P.v);
    out.force(P_, f * e);
    out.force(Q_, -f * e);
  }

 private:
  u::Point P_, Q_;
  double k_ = 0, c_ = 0, l0_ = 0;
  bool free_length_given_ = false;
};

class TestLag : public u::Element {
 public:
  void configure(u::Setup& s) override {
    input_ = s.expression("input");
    tau_ = s.number("tau");
    s.add_state("y", s.number("initial"));
  }
  void rates(const u::Context& ctx, double* c_dot) const override {
    c_dot[0] = (ctx.value(input_) - ctx.state(0)) / tau_;
  }

 private:
  u::Expression input_;
  double tau_ = 1;
};

class TestFailing : public u::Element {
 public:
  void configure(u::Setup& s) override {
    at_ = s.point("point");
    after_ = s.number("after");
    nan_ = std::string(s.string("mode")) == "nan";
  }
  void loads(const u::Context& ctx, u::Loads& out) override {
    if (ctx.time() <= after_) return;
    if (!nan_) throw std::runtime_error("the tire left its table");
    out.force(at_, {std::numeric_limits<double>::quiet_NaN(), 0, 0});
  }

 private:
  u::Point at_;
  double after_ = 0;
  bool nan_ = true;
};

inline void register_test_elements(u::Registry& r) {
  using P = u::ParamSpec;
  u::add_element<TestSpring>(r, "test_spring", u::Role::kForce, "linear spring-damper between two points",
                             {P::body("body1"), P::point("point1", "body1"), P::body("body2"),
                              P::point("point2", "body2"), P::number("stiffness").non_negative(),
                              P::number("damping", 0.0).non_negative(),
                              P::number("free_length", 0.0).non_negative().describe("f = 0 there (m); default: the length at t = 0")});
  u::add_element<TestLag>(r, "test_lag", u::Role::kStateEquation, "first-order lag",
                          {P::expression("input"), P::number("tau").positive(), P::number("initial", 0.0)});
  u::add_element<TestFailing>(r, "test_failing", u::Role::kForce, "fails after a time",
                              {P::body("body"), P::point("point", "body", {0, 0, 0}), P::number("after"),
                               P::string("mode", "nan").one_of("nan|throw")});
}

// Registers the test elements in this program's in-process registry, once.
inline void ensure_test_elements() {
  static const bool done = register_user_elements(&register_test_elements).empty();
  (void)done;
}

}  // namespace gimbal::test
