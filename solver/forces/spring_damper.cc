#include "solver/forces/spring_damper.h"

#include <algorithm>

namespace gimbal {

namespace {

using Params = SpringDamperParams;

// d = r_j + A_j s'ⱼ − r_i − A_i s'ᵢ, ℓ = |d|, u = d/ℓ, ℓ̇ = uᵀḋ   (method.md §6.1)
struct Geometry {
  double l = 0, ldot = 0;
  Vec3 u = Vec3::Zero();
};

// modes_i/j: the points' attachments to flexible bodies (null: rigid), through the marker layer.
Geometry geometry(const Params& p, const BodyKinematics& bodies, const AttachmentModes* modes_i = nullptr,
                  const AttachmentModes* modes_j = nullptr) {
  const BodyKin& ki = bodies[p.body_i];
  const BodyKin& kj = bodies[p.body_j];
  const VectorMotion si = vector_motion(ki, p.point_i_local, point_modes(modes_i), true);
  const VectorMotion sj = vector_motion(kj, p.point_j_local, point_modes(modes_j), true);
  const Vec3 d = kj.r + sj.a - ki.r - si.a;
  const Vec3 dd = kj.rd + sj.a_dot - ki.rd - si.a_dot;
  Geometry g;
  g.l = d.norm();
  g.u = g.l > 1e-12 ? Vec3(d / g.l) : Vec3::Zero();
  g.ldot = g.u.dot(dd);
  return g;
}

// A string (tension_only): slack (ℓ ≤ ℓ₀) pulls nothing; taut, f = f_s + min(f_s, f_d) when that
// is > 0, else 0, with f_s = k(ℓ − ℓ₀) + a and f_d = c ℓ̇ — the capped damping form of the tire's
// radial force (docs/method.md §6.4): continuous at ℓ = ℓ₀, never pushing.
double string_tension(double stretch, double spring, double damper) {
  if (stretch <= 0) return 0;
  const double f = spring + std::min(spring, damper);
  return f > 0 ? f : 0;
}

class SpringDamper : public ForceInstance {
 public:
  SpringDamper(const Params& p, const ExprScope& scope, ExprContext* ctx)
      : p_(p), stiffness_(p.stiffness, scope, ctx), damping_(p.damping, scope, ctx),
        actuator_(p.actuator, scope, ctx), free_length_(p.free_length, scope, ctx),
        linear_(p.stiffness.is_constant()) {}

  void initialize(const ForceEnv& env) override {
    // On a flexible body the points move with its nodes (docs/method.md §7.5).
    if (p_.body_i >= 0) modes_i_ = attachment_modes(env.model.bodies[static_cast<size_t>(p_.body_i)], p_.point_i_local, Mat3::Identity(), SourceLoc());
    if (p_.body_j >= 0) modes_j_ = attachment_modes(env.model.bodies[static_cast<size_t>(p_.body_j)], p_.point_j_local, Mat3::Identity(), SourceLoc());
    free_value_ = p_.free_length_given ? free_length_.evaluate() : geometry(p_, env.bodies, mi(), mj()).l;
  }

  // +f u on body i at P, −f u on body j at Q   ([P84] eq. 22)
  void add_loads(const ForceEnv& env, ForceAccumulator* acc) override {
    const Geometry g = geometry(p_, env.bodies, mi(), mj());
    env.ctx->l = g.l;
    env.ctx->ldot = g.ldot;
    const double spring = stiffness_.evaluate() * (g.l - free_value_) + actuator_.evaluate();
    const double damper = damping_.evaluate() * g.ldot;
    const double force = p_.tension_only ? string_tension(g.l - free_value_, spring, damper) : spring + damper;
    acc->add_point_force(p_.body_i, p_.point_i_local, force * g.u, mi());
    acc->add_point_force(p_.body_j, p_.point_j_local, -force * g.u, mj());
  }

  // ½ k (ℓ − ℓ₀)² for a constant stiffness (the potential of a nonlinear one is not tracked).
  bool has_potential() const override { return linear_; }
  double potential(const ForceEnv& env) const override {
    if (!linear_) return 0;
    double x = geometry(p_, env.bodies, mi(), mj()).l - free_value_;
    if (p_.tension_only && x < 0) x = 0;
    return 0.5 * p_.stiffness.value * x * x;
  }

  double measure(MeasureKind kind, const ForceEnv& env) const override {
    const Geometry g = geometry(p_, env.bodies, mi(), mj());
    if (kind == MeasureKind::kSpringLength) return g.l;
    if (kind == MeasureKind::kSpringRate) return g.ldot;
    return ForceInstance::measure(kind, env);
  }

 private:
  const Params& p_;
  CompiledExpr stiffness_, damping_, actuator_, free_length_;
  const AttachmentModes* mi() const { return modes_i_.get(); }
  const AttachmentModes* mj() const { return modes_j_.get(); }
  bool linear_;
  double free_value_ = 0;  // ℓ₀ in use
  std::shared_ptr<const AttachmentModes> modes_i_, modes_j_;
};

class SpringDamperKind : public ForceKind {
 public:
  std::vector<std::string> keys() const override {
    return {"body1", "point1", "body2", "point2", "stiffness", "damping", "free_length", "actuator", "tension_only"};
  }

  std::shared_ptr<ForceParams> parse(ForceParseContext& ctx, const YAML::Node& n,
                                     const std::string& what) const override {
    auto p = std::make_shared<Params>();
    SceneReader& r = ctx.reader();
    if (r.require(n, "body1", what)) p->body_i = ctx.body(n["body1"], what + " body1");
    if (r.require(n, "body2", what)) p->body_j = ctx.body(n["body2"], what + " body2");
    if (p->body_i != -2 && r.require(n, "point1", what))
      p->point_i_local = ctx.point(n["point1"], p->body_i, what + " point1").value_or(Vec3::Zero());
    if (p->body_j != -2 && r.require(n, "point2", what))
      p->point_j_local = ctx.point(n["point2"], p->body_j, what + " point2").value_or(Vec3::Zero());
    p->stiffness = ctx.expr_or(n, "stiffness", what, 0);
    p->damping = ctx.expr_or(n, "damping", what, 0);
    p->actuator = ctx.expr_or(n, "actuator", what, 0);
    if (n["tension_only"]) p->tension_only = r.boolean(n["tension_only"], what + " tension_only").value_or(false);
    p->free_length_given = static_cast<bool>(n["free_length"]);
    if (p->free_length_given) {
      p->free_length = ctx.expr_or(n, "free_length", what, 0);
    } else if (p->body_i != -2 && p->body_j != -2) {
      // The length at t = 0 before assembly (the solver uses the assembled one, initialize()).
      const InitialKinematics at_rest(ctx.model());
      p->free_length = Expr::constant(geometry(*p, at_rest.bodies()).l);
    }
    if (p->body_i == p->body_j && p->body_i != -2) r.error(n["body2"], what + ": body1 and body2 are the same body");
    return p;
  }

  std::vector<ExprField> expressions(ForceParams& params) const override {
    auto& p = static_cast<Params&>(params);
    const unsigned vars = kVarT | kVarMeasures | kVarSpring;
    return {{&p.stiffness, "stiffness", vars}, {&p.damping, "damping", vars},
            {&p.actuator, "actuator", vars}, {&p.free_length, "free_length", vars}};
  }

  double initial_measure(const ForceElement& f, MeasureKind kind, const BodyKinematics& bodies) const override {
    return kind == MeasureKind::kSpringLength ? geometry(f.as<Params>(), bodies).l : 0.0;
  }
  void initial_variables(const ForceElement& f, const BodyKinematics& bodies, ExprContext* ctx) const override {
    ctx->l = geometry(f.as<Params>(), bodies).l;
  }

  std::unique_ptr<ForceInstance> compile(const ForceElement& f, const ExprScope& scope,
                                         ExprContext* ctx) const override {
    return std::make_unique<SpringDamper>(f.as<Params>(), scope, ctx);
  }

  void to_json(const ForceElement& f, const Model& m, nlohmann::json* out) const override {
    const Params& p = f.as<Params>();
    (*out)["draw"] = p.tension_only ? "line" : "helix";  // a string is drawn as a straight line
    (*out)["body1"] = m.body_name(p.body_i);
    (*out)["point1"] = {p.point_i_local.x(), p.point_i_local.y(), p.point_i_local.z()};
    (*out)["body2"] = m.body_name(p.body_j);
    (*out)["point2"] = {p.point_j_local.x(), p.point_j_local.y(), p.point_j_local.z()};
  }
};

}  // namespace

const ForceKind& spring_damper_kind() {
  static const SpringDamperKind kind;
  return kind;
}

}  // namespace gimbal
