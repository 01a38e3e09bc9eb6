#include "solver/forces/torsional_spring_damper.h"

namespace gimbal {

namespace {

using Params = TorsionalSpringDamperParams;

class TorsionalSpringDamper : public ForceInstance {
 public:
  TorsionalSpringDamper(const Params& p, const ExprScope& scope, ExprContext* ctx)
      : p_(p), stiffness_(p.stiffness, scope, ctx), damping_(p.damping, scope, ctx),
        actuator_(p.actuator, scope, ctx), free_angle_(p.free_angle, scope, ctx),
        linear_(p.stiffness.is_constant()) {}

  void initialize(const ForceEnv& env) override {
    free_value_ = p_.free_angle_given ? free_angle_.evaluate() : env.joints.angle(p_.joint);
  }

  // n = k_t(θ − θ0) + c_t θ̇ + a_t: +n h_i on body i, −n h_i on body j  ([P84] eq. 23)
  void add_loads(const ForceEnv& env, ForceAccumulator* acc) override {
    const Vec3 h = env.joints.axis(p_.joint);
    const double theta = env.joints.angle(p_.joint);
    const double thetadot = env.joints.angle_rate(p_.joint);
    env.ctx->theta = theta;
    env.ctx->thetadot = thetadot;
    const double torque = stiffness_.evaluate() * (theta - free_value_) + damping_.evaluate() * thetadot +
                          actuator_.evaluate();
    // on a flexible body the couple acts on the joint's node, whose small rotation θ includes
    // (method.md §7.2: Ψ_kᵀ AᵀT on the modal rows)
    acc->add_couple(p_.body_i, torque * h, env.joints.modes_i(p_.joint));
    acc->add_couple(p_.body_j, -torque * h, env.joints.modes_j(p_.joint));
  }

  // ½ k_t (θ − θ₀)² for a constant stiffness.
  bool has_potential() const override { return linear_; }
  double potential(const ForceEnv& env) const override {
    if (!linear_) return 0;
    const double th = env.joints.angle(p_.joint) - free_value_;
    return 0.5 * p_.stiffness.value * th * th;
  }

 private:
  const Params& p_;
  CompiledExpr stiffness_, damping_, actuator_, free_angle_;
  bool linear_;
  double free_value_ = 0;  // θ₀ in use
};

class TorsionalSpringDamperKind : public ForceKind {
 public:
  std::vector<std::string> keys() const override {
    return {"joint", "stiffness", "damping", "free_angle", "actuator"};
  }

  std::shared_ptr<ForceParams> parse(ForceParseContext& ctx, const YAML::Node& n,
                                     const std::string& what) const override {
    auto p = std::make_shared<Params>();
    SceneReader& r = ctx.reader();
    if (r.require(n, "joint", what)) {
      p->joint = ctx.joint(n["joint"], what);
      if (p->joint >= 0) {
        const Joint& j = ctx.model().joints[static_cast<size_t>(p->joint)];
        if (j.type != "revolute" && j.type != "cylindrical")
          r.error(n["joint"], what + ": joint '" + j.name + "' is " + j.type +
                                  "; a torsional spring-damper needs a revolute or cylindrical joint");
        p->body_i = j.body_i;
        p->body_j = j.body_j;
      }
    }
    p->stiffness = ctx.expr_or(n, "stiffness", what, 0);
    p->damping = ctx.expr_or(n, "damping", what, 0);
    p->actuator = ctx.expr_or(n, "actuator", what, 0);
    p->free_angle_given = static_cast<bool>(n["free_angle"]);
    p->free_angle = ctx.expr_or(n, "free_angle", what, 0, /*angle=*/true);
    return p;
  }

  std::vector<ExprField> expressions(ForceParams& params) const override {
    auto& p = static_cast<Params&>(params);
    const unsigned vars = kVarT | kVarMeasures | kVarTorsion;
    return {{&p.stiffness, "stiffness", vars}, {&p.damping, "damping", vars},
            {&p.actuator, "actuator", vars}, {&p.free_angle, "free_angle", vars}};
  }

  std::unique_ptr<ForceInstance> compile(const ForceElement& f, const ExprScope& scope,
                                         ExprContext* ctx) const override {
    return std::make_unique<TorsionalSpringDamper>(f.as<Params>(), scope, ctx);
  }

  void to_json(const ForceElement& f, const Model& m, nlohmann::json* out) const override {
    const Params& p = f.as<Params>();
    (*out)["draw"] = "none";
    (*out)["joint"] = p.joint >= 0 ? m.joints[static_cast<size_t>(p.joint)].name : std::string();
    (*out)["body1"] = m.body_name(p.body_i);
    (*out)["body2"] = m.body_name(p.body_j);
  }
};

}  // namespace

const ForceKind& torsional_spring_damper_kind() {
  static const TorsionalSpringDamperKind kind;
  return kind;
}

}  // namespace gimbal
