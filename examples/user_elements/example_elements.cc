// An example library of Gimbal user elements (docs/user_elements.md walks through it), built by
// CMake as libgimbal_example_elements.so and loaded by the scenes that name it:
//
//   forces:
//     - {name: mount, type: user, element: hardening_spring, library: libgimbal_example_elements.so,
//        parameters: {body1: ground, point1: [0, 0, 0], body2: engine, point2: [0, 0, 0.1],
//                     stiffness: 2.0e4, cubic: 5.0e6, damping: 80}}
//
// It includes only the user-element header, whose version its entry point reports.
#include <string_view>

#include "solver/user/gimbal_user.h"

namespace {

namespace u = gimbal::user;

// A hardening spring-damper between two body points P and Q (a rubber mount, a bump stop):
// with x = ℓ − ℓ₀ and u the unit vector P→Q, the tension f = k x + k₃ x³ + c ℓ̇ pulls P along +u
// and Q along −u ([P84] eq. 22 with a cubic stiffness term).
class HardeningSpring : public u::Element {
 public:
  void configure(u::Setup& s) override {
    P_ = s.point("point1");
    Q_ = s.point("point2");
    k_ = s.number("stiffness");
    k3_ = s.number("cubic");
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
    if (l < 1e-12) return;  // coincident points: no direction, no force
    const u::Vec3 e = d / l;
    const double x = l - l0_, ldot = u::dot(e, Q.v - P.v);
    const double f = k_ * x + k3_ * x * x * x + c_ * ldot;
    out.force(P_, f * e);
    out.force(Q_, -f * e);
  }

 private:
  u::Point P_, Q_;
  double k_ = 0, k3_ = 0, c_ = 0, l0_ = 0;
  bool free_length_given_ = false;
};

// An actuator with first-order lag, a force element with its own ODE state: the force F it
// applies at a body point along a direction follows its command with time constant τ,
// Ḟ = (F_cmd(t) − F)/τ. Scenes read the state as state(<element name>.force).
class LagActuator : public u::Element {
 public:
  void configure(u::Setup& s) override {
    at_ = s.point("point");
    body_ = s.body("body");
    direction_ = s.vec3("direction");
    body_frame_ = std::string_view(s.string("frame")) == "body";
    command_ = s.expression("command");
    tau_ = s.number("tau");
    s.add_state("force", s.number("initial"));
  }

  void loads(const u::Context& ctx, u::Loads& out) override {
    const u::Vec3 n = body_frame_ ? ctx.body(body_).to_global(direction_) : direction_;
    out.force(at_, ctx.state(0) * n);
  }

  void rates(const u::Context& ctx, double* c_dot) const override {
    c_dot[0] = (ctx.value(command_) - ctx.state(0)) / tau_;
  }

 private:
  u::Point at_;
  u::Body body_;
  u::Vec3 direction_;
  bool body_frame_ = false;
  u::Expression command_;
  double tau_ = 1;
};

}  // namespace

GIMBAL_USER_ELEMENTS(registry) {
  using P = u::ParamSpec;
  u::add_element<HardeningSpring>(
      registry, "hardening_spring", u::Role::kForce, "spring-damper with a cubic stiffness term between two points",
      {P::body("body1"), P::point("point1", "body1"), P::body("body2"), P::point("point2", "body2"),
       P::number("stiffness").non_negative().describe("linear stiffness k (N/m)"),
       P::number("cubic", 0.0).non_negative().describe("cubic stiffness k3 (N/m^3)"),
       P::number("damping", 0.0).non_negative().describe("damping c (N s/m)"),
       P::number("free_length", 0.0).non_negative().describe("free length (m); default: the length at t = 0")});
  u::add_element<LagActuator>(
      registry, "lag_actuator", u::Role::kForce, "force along a direction following its command with a lag",
      {P::body("body"), P::point("point", "body", {0, 0, 0}), P::vec3("direction").normalized(),
       P::string("frame", "global").one_of("global|body"),
       P::expression("command").describe("the commanded force (N), an expression of t and system measures"),
       P::number("tau").positive().describe("time constant (s)"), P::number("initial", 0.0)});
}
