#include "solver/forces/joint_friction.h"

#include <cmath>
#include <limits>

namespace gimbal {

namespace {

using Params = JointFrictionParams;

// Quantities q(element): the slip rate, the normal load and the friction force or torque.
enum Quantity { kSlip, kLoad, kFriction, kTorque };
const std::vector<std::string> kQuantityNames = {"slip", "load", "friction", "friction_torque"};

class JointFriction : public ForceInstance {
 public:
  explicit JointFriction(const Params& p) : p_(p) {}

  // revolute: τ = F(θ̇, L) − τ₀ s(θ̇) about h on body2 (−τ on body1); translational: f = F(v, L)
  // − f₀ s(v) along h at body2's joint point; cylindrical: both from one slip speed
  // (models/friction.h). F, T: the reaction on body2 (global), of the last acceleration solve.
  void add_loads(const ForceEnv& env, ForceAccumulator* acc) override {
    const Loads l = loads(env);
    last_ = l;
    const Vec3 h = env.joints.axis(p_.joint);
    if (l.torque != 0) {
      acc->add_couple(p_.body_j, l.torque * h);
      acc->add_couple(p_.body_i, -l.torque * h);
    }
    if (l.force != 0) {
      const BodyKin& kj = env.bodies[p_.body_j];
      const Vec3 P = p_.body_j >= 0 ? Vec3(kj.r + kj.A * p_.point_j_local) : p_.point_j_local;
      acc->add_point_force(p_.body_j, p_.point_j_local, l.force * h);
      if (p_.body_i >= 0) {
        const BodyKin& ki = env.bodies[p_.body_i];
        acc->add_point_force(p_.body_i, ki.A.transpose() * (P - ki.r), -l.force * h);
      }
    }
  }

  double quantity(int q, const ForceEnv& env) const override {
    switch (q) {
      case kSlip: return last_.slip;
      case kLoad: return last_.load;
      case kFriction: return last_.force;
      case kTorque: return last_.torque;
      default: return std::numeric_limits<double>::quiet_NaN();
    }
  }

 private:
  struct Loads {
    double slip = 0, load = 0, force = 0, torque = 0;
  };

  Loads loads(const ForceEnv& env) const {
    const MeasureProvider* m = env.ctx->measures;
    Vec3 F = Vec3::Zero(), T = Vec3::Zero();
    if (m) {
      F = Vec3(m->measure(MeasureKind::kJointFX, p_.joint), m->measure(MeasureKind::kJointFY, p_.joint),
               m->measure(MeasureKind::kJointFZ, p_.joint));
      T = Vec3(m->measure(MeasureKind::kJointTX, p_.joint), m->measure(MeasureKind::kJointTY, p_.joint),
               m->measure(MeasureKind::kJointTZ, p_.joint));
    }
    const Vec3 h = env.joints.axis(p_.joint);
    const double s_over = p_.law.stiction_velocity;
    Loads l;
    switch (p_.type) {
      case FrictionJoint::kRevolute: {
        l.slip = env.joints.angle_rate(p_.joint);
        l.load = models::revolute_friction_load(p_.geometry, F, T, h);
        l.torque = models::friction_force(p_.law, l.slip, l.load) -
                   p_.geometry.preload * models::regularized_sign(l.slip, s_over, p_.law.regularization);
        break;
      }
      case FrictionJoint::kTranslational: {
        env.joints.axial(p_.joint, &l.slip);
        l.load = models::translational_friction_load(p_.geometry, F, T, h);
        l.force = models::friction_force(p_.law, l.slip, l.load) -
                  p_.geometry.preload * models::regularized_sign(l.slip, s_over, p_.law.regularization);
        break;
      }
      case FrictionJoint::kCylindrical: {
        double v_axial = 0;
        env.joints.axial(p_.joint, &v_axial);
        const double omega = env.joints.angle_rate(p_.joint);
        const models::CylindricalFriction c =
            models::cylindrical_friction(p_.law, p_.geometry, v_axial, omega, F, T, h);
        const Vec3 Fp = F - F.dot(h) * h, Tp = T - T.dot(h) * h;
        l.slip = std::hypot(v_axial, p_.geometry.pin_radius * omega);
        l.load = Fp.norm() + (p_.geometry.bending_arm > 0 ? Tp.norm() / p_.geometry.bending_arm : 0.0);
        l.force = c.force;
        l.torque = c.torque;
        break;
      }
    }
    return l;
  }

  const Params& p_;
  Loads last_;
};

// A non-negative length or load at key (0 when absent).
double non_negative(SceneReader& r, const YAML::Node& n, const char* key, const std::string& what,
                    const char* unit) {
  if (!n[key]) return 0;
  const double v = r.number(n[key], what + " " + key).value_or(0);
  if (v < 0) r.error(n[key], what + ": " + key + " must be >= 0 (" + unit + ")");
  return v;
}

class JointFrictionKind : public ForceKind {
 public:
  std::vector<std::string> keys() const override {
    std::vector<std::string> k = {"joint"};
    for (const auto& s : joint_friction_keys()) k.push_back(s);
    return k;
  }

  std::shared_ptr<ForceParams> parse(ForceParseContext& ctx, const YAML::Node& n,
                                     const std::string& what) const override {
    auto p = std::make_shared<Params>();
    SceneReader& r = ctx.reader();
    if (!r.require(n, "joint", what)) return p;
    p->joint = ctx.joint(n["joint"], what);
    if (p->joint < 0) return p;
    read_joint_friction(r, n, what, ctx.model().joints[static_cast<size_t>(p->joint)], p.get());
    return p;
  }

  std::vector<ExprField> expressions(ForceParams&) const override { return {}; }
  const std::vector<std::string>& quantity_names() const override { return kQuantityNames; }

  std::unique_ptr<ForceInstance> compile(const ForceElement& f, const ExprScope&, ExprContext*) const override {
    return std::make_unique<JointFriction>(f.as<Params>());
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

const std::vector<std::string>& joint_friction_keys() {
  static const std::vector<std::string> keys = {
      "mu", "stiction_velocity", "transition_velocity", "stribeck_velocity", "stribeck_exponent", "viscous",
      "regularization", "pin_radius", "friction_arm", "bending_arm", "reaction_arm", "overlap_length", "preload"};
  return keys;
}

void read_joint_friction(SceneReader& r, const YAML::Node& n, const std::string& what, const Joint& joint,
                         JointFrictionParams* p) {
  p->body_i = joint.body_i;
  p->body_j = joint.body_j;
  p->point_j_local = joint.frame_j.s_local;
  if (joint.type == "revolute") p->type = FrictionJoint::kRevolute;
  else if (joint.type == "translational") p->type = FrictionJoint::kTranslational;
  else if (joint.type == "cylindrical") p->type = FrictionJoint::kCylindrical;
  else
    r.error(n, what + ": joint '" + joint.name + "' is " + joint.type +
                   "; joint friction needs a revolute, translational or cylindrical joint");
  models::FrictionLaw& law = p->law;
  // mu: μ (static = kinetic) or [μ_s, μ_k]
  if (r.require(n, "mu", what)) {
    const auto mu = n["mu"].IsScalar() ? r.numbers_of_scalar(n["mu"], what + " mu") : r.numbers(n["mu"], what + " mu", 1, 2);
    if (mu) {
      law.mu_static = (*mu)[0];
      law.mu_kinetic = mu->size() > 1 ? (*mu)[1] : (*mu)[0];
      if (law.mu_static < 0 || law.mu_kinetic < 0 || law.mu_kinetic > law.mu_static)
        r.error(n["mu"], what + ": mu must be μ or [μ_static, μ_kinetic] with 0 <= μ_kinetic <= μ_static");
    }
  }
  if (n["stiction_velocity"]) {
    law.stiction_velocity = r.number(n["stiction_velocity"], what + " stiction_velocity").value_or(1e-3);
    if (!(law.stiction_velocity > 0))
      r.error(n["stiction_velocity"], what + ": stiction_velocity must be > 0 (m/s, or rad/s for a revolute)");
  }
  law.transition_velocity = non_negative(r, n, "transition_velocity", what, "m/s or rad/s");
  if (law.transition_velocity > 0 && law.transition_velocity <= law.stiction_velocity)
    r.error(n["transition_velocity"], what + ": transition_velocity must be > stiction_velocity");
  law.stribeck_velocity = non_negative(r, n, "stribeck_velocity", what, "m/s or rad/s");
  if (n["stribeck_exponent"]) {
    law.stribeck_exponent = r.number(n["stribeck_exponent"], what + " stribeck_exponent").value_or(2);
    if (!(law.stribeck_exponent > 0)) r.error(n["stribeck_exponent"], what + ": stribeck_exponent must be > 0");
  }
  law.viscous = non_negative(r, n, "viscous", what, "N s/m or N m s/rad");
  if (n["regularization"]) {
    const auto s = r.string(n["regularization"], what + " regularization").value_or("linear");
    if (s == "tanh") law.regularization = models::Regularization::kTanh;
    else if (s != "linear") r.error(n["regularization"], what + ": regularization must be 'linear' or 'tanh'");
  }
  models::JointFrictionGeometry& g = p->geometry;
  g.pin_radius = non_negative(r, n, "pin_radius", what, "m");
  g.friction_arm = non_negative(r, n, "friction_arm", what, "m");
  g.bending_arm = non_negative(r, n, "bending_arm", what, "m");
  g.reaction_arm = non_negative(r, n, "reaction_arm", what, "m");
  g.overlap_length = non_negative(r, n, "overlap_length", what, "m");
  g.preload = non_negative(r, n, "preload", what, "N or N m");
  const bool sliding = p->type == FrictionJoint::kTranslational;
  if (!sliding && !(g.pin_radius > 0))
    r.error(n, what + ": a " + joint.type + " joint's friction needs pin_radius > 0 (m)");
  const auto misplaced = [&](const char* key, bool ok) {
    if (n[key] && !ok) r.error(n[key], what + ": " + key + " does not apply to a " + joint.type + " joint");
  };
  misplaced("pin_radius", !sliding);
  misplaced("friction_arm", p->type == FrictionJoint::kRevolute);
  misplaced("bending_arm", !sliding);
  misplaced("reaction_arm", sliding);
  misplaced("overlap_length", sliding);
  misplaced("preload", p->type != FrictionJoint::kCylindrical);
}

const ForceKind& joint_friction_kind() {
  static const JointFrictionKind kind;
  return kind;
}

}  // namespace gimbal
