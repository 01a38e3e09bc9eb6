#include "solver/forces/tire_force.h"

#include <cmath>
#include <limits>

#include "solver/models/disc_contact.h"

namespace gimbal {

namespace {

using Params = TireParams;

// Quantities q(element), of the last force evaluation (the contact is solved once per evaluation).
enum Quantity { kDepth, kNormal, kFx, kFy, kMz, kKappa, kSlipAngle, kContactX, kContactY, kContactZ, kInContact };
const std::vector<std::string> kQuantityNames = {"depth", "normal_force", "fx", "fy", "mz", "kappa", "slip_angle",
                                                 "contact_x", "contact_y", "contact_z", "in_contact"};

struct TireState {
  models::DiscContact contact;
  double fz = 0, delta_dot = 0;
  models::Slip slip;                // the slip the forces use (relaxed where σ > 0)
  models::FialaForces fiala;
  double rolling = 0;  // rolling-resistance moment about a
  double vx = 0, vy = 0, spin = 0, loaded_radius = 0;   // for the relaxation rates
};

// The relaxed slips are the element's own states: "kappa" when σ_x > 0, "alpha" when σ_y > 0.
std::vector<ElementState> relaxation_states(const Params& p) {
  std::vector<ElementState> out;
  if (p.has_slip && p.sigma_x > 0) out.push_back({"kappa", 0.0});
  if (p.has_slip && p.sigma_y > 0) out.push_back({"alpha", 0.0});
  return out;
}

class Tire : public ForceInstance {
 public:
  explicit Tire(const Params& p) : p_(p), relax_x_(p.has_slip && p.sigma_x > 0), relax_y_(p.has_slip && p.sigma_y > 0) {}

  int num_states() const override { return int(relax_x_) + int(relax_y_); }
  void initial_states(double* c0) const override {   // an undeformed tread: no slip carried in
    for (int k = 0; k < num_states(); ++k) c0[k] = 0;
  }
  // σ_x κ̇ = (Ω R_l − V_x) − |V_x| κ, σ_y α̇ = V_y − |V_x| tan α (models/tire.h) at the state of the
  // last load evaluation (the system evaluates loads, then rates, at each point); held while the
  // wheel is off the road.
  void state_rates(const ForceEnv&, const double* c, double* c_dot) const override {
    int k = 0;
    const bool on = s_.contact.in_contact;
    const models::SlipRates r = on ? models::slip_relaxation_rates(s_.vx, s_.vy, s_.spin, s_.loaded_radius,
                                                                   relax_x_ ? c[0] : 0.0, relax_y_ ? c[int(relax_x_)] : 0.0,
                                                                   relax_x_ ? p_.sigma_x : 1.0, relax_y_ ? p_.sigma_y : 1.0)
                                   : models::SlipRates();
    if (relax_x_) c_dot[k++] = r.kappa_dot;
    if (relax_y_) c_dot[k++] = r.alpha_dot;
  }

  // F = F_z n + F_x x_c + F_y y_c at the contact point p, M_z n + M_y a on the wheel
  // (docs/method.md §6.7).
  void add_loads(const ForceEnv& env, ForceAccumulator* acc) override {
    s_ = TireState();
    const BodyKin& b = env.bodies[p_.wheel];
    const Vec3 c = b.r + b.A * p_.centre_local;
    const Vec3 a = b.A * p_.axis_local;
    s_.contact = models::disc_contact(*p_.road_model, c, a, p_.radius);
    if (!s_.contact.in_contact) return;
    const models::DiscContact& k = s_.contact;
    const Vec3 omega = env.bodies.omega(p_.wheel);
    const Vec3 v_c = b.rd + omega.cross(b.A * p_.centre_local);
    // δ̇ = −v_cᵀn: the centre's approach along the normal (the road is fixed)
    s_.delta_dot = -v_c.dot(k.normal);
    s_.fz = models::radial_force(p_.stiffness, p_.damping, k.depth, s_.delta_dot);
    const double spin = omega.dot(a), loaded_radius = p_.radius - k.depth;
    if (p_.has_slip) {
      s_.vx = v_c.dot(k.longitudinal);
      s_.vy = v_c.dot(k.lateral);
      s_.spin = spin;
      s_.loaded_radius = loaded_radius;
      s_.slip = models::slip_from_velocity(s_.vx, s_.vy, spin, loaded_radius, p_.v_min);
      const double* c = env.c + state_offset;   // the relaxed slips replace the instantaneous ones
      if (relax_x_) s_.slip.kappa = c[0];
      if (relax_y_) {
        s_.slip.alpha = c[int(relax_x_)];
        s_.slip.tan_alpha = std::tan(s_.slip.alpha);
      }
      s_.fiala = models::fiala(p_.fiala, s_.slip.kappa, s_.slip.alpha, s_.fz);
    }
    s_.rolling = models::rolling_resistance_moment(p_.rolling_resistance, s_.fz, loaded_radius, spin, p_.rolling_velocity);
    const Vec3 F = s_.fz * k.normal + s_.fiala.fx * k.longitudinal + s_.fiala.fy * k.lateral;
    acc->add_point_force(p_.wheel, b.A.transpose() * (k.point - b.r), F);
    acc->add_couple(p_.wheel, s_.fiala.mz * k.normal + s_.rolling * a);
  }

  double quantity(int q, const ForceEnv&) const override {
    switch (q) {
      case kDepth: return s_.contact.depth;
      case kNormal: return s_.fz;
      case kFx: return s_.fiala.fx;
      case kFy: return s_.fiala.fy;
      case kMz: return s_.fiala.mz;
      case kKappa: return s_.slip.kappa;
      case kSlipAngle: return s_.slip.alpha;
      case kContactX: return s_.contact.point.x();
      case kContactY: return s_.contact.point.y();
      case kContactZ: return s_.contact.point.z();
      case kInContact: return s_.contact.in_contact ? 1.0 : 0.0;
      default: return std::numeric_limits<double>::quiet_NaN();
    }
  }

 private:
  const Params& p_;
  const bool relax_x_, relax_y_;
  TireState s_;
};

// A number > 0 (or >= 0) at key of map n.
double read_positive(SceneReader& r, const YAML::Node& n, const char* key, const std::string& what,
                     const char* unit, bool allow_zero = false) {
  const double v = r.number(n[key], what + " " + key).value_or(allow_zero ? 0.0 : 1.0);
  if (v < 0 || (v == 0 && !allow_zero))
    r.error(n[key], what + ": " + key + " must be " + (allow_zero ? ">= 0" : "> 0") + " (" + unit + ")");
  return v;
}

void read_radial(SceneReader& r, const YAML::Node& n, const std::string& what, Params* p) {
  if (!r.require(n, "radial", what)) return;
  const YAML::Node rad = n["radial"];
  const std::string rw = what + " radial";
  if (!r.check_map(rad, rw, {"stiffness", "damping"}) || !r.require(rad, "stiffness", rw)) return;
  p->stiffness = read_positive(r, rad, "stiffness", rw, "N/m");
  if (rad["damping"]) p->damping = read_positive(r, rad, "damping", rw, "N s/m", true);
}

// slip: {model: fiala, mu: [μ_max, μ_min] or μ, cs: C_s, calpha: C_α, v_min, relaxation: σ or [σ_x, σ_y]}
void read_slip(SceneReader& r, const YAML::Node& n, const std::string& what, Params* p) {
  const YAML::Node s = n["slip"];
  if (!s) return;
  const std::string sw = what + " slip";
  if (!r.check_map(s, sw, {"model", "mu", "cs", "calpha", "v_min", "relaxation"})) return;
  if (s["model"]) {
    const auto m = r.string(s["model"], sw + " model");
    if (m && *m != "fiala") r.error(s["model"], sw + ": model must be 'fiala', got '" + *m + "'");
  }
  bool ok = r.require(s, "mu", sw);
  ok = r.require(s, "cs", sw) && ok;
  ok = r.require(s, "calpha", sw) && ok;
  if (!ok) return;
  p->has_slip = true;
  const YAML::Node mu_node = s["mu"];
  if (const auto mu = mu_node.IsScalar() ? r.numbers_of_scalar(mu_node, sw + " mu") : r.numbers(mu_node, sw + " mu", 1, 2)) {
    p->fiala.mu_max = (*mu)[0];
    p->fiala.mu_min = mu->size() > 1 ? (*mu)[1] : (*mu)[0];
    if (!(p->fiala.mu_min > 0) || p->fiala.mu_min > p->fiala.mu_max)
      r.error(s["mu"], sw + ": mu must be μ or [μ_max, μ_min] with 0 < μ_min <= μ_max");
  }
  p->fiala.c_slip = read_positive(r, s, "cs", sw, "N per unit slip");
  p->fiala.c_alpha = read_positive(r, s, "calpha", sw, "N/rad");
  if (s["v_min"]) p->v_min = read_positive(r, s, "v_min", sw, "m/s");
  if (const YAML::Node rel = s["relaxation"]) {
    const auto sigma = rel.IsScalar() ? r.numbers_of_scalar(rel, sw + " relaxation") : r.numbers(rel, sw + " relaxation", 2, 2);
    if (sigma) {
      p->sigma_x = (*sigma)[0];
      p->sigma_y = sigma->size() > 1 ? (*sigma)[1] : (*sigma)[0];
      if (p->sigma_x < 0 || p->sigma_y < 0)
        r.error(rel, sw + ": relaxation must be σ or [σ_x, σ_y], lengths >= 0 (m)");
    }
  }
}

// A tire's wheel is expected to turn on a revolute-like joint: a warning otherwise.
void check_wheel_joint(ForceParseContext& ctx, const YAML::Node& n, const std::string& what, int wheel) {
  for (const Joint& j : ctx.model().joints)
    if ((j.body_i == wheel || j.body_j == wheel) && (j.type == "revolute" || j.type == "cylindrical")) return;
  ctx.warning(n, what + ": wheel '" + ctx.model().body_name(wheel) +
                     "' is not attached by a revolute or cylindrical joint; the tire acts on it as a free body");
}

class TireKind : public ForceKind {
 public:
  std::vector<std::string> keys() const override {
    return {"wheel", "centre", "axis", "radius", "width", "road", "radial", "slip", "rolling_resistance",
            "rolling_velocity"};
  }

  std::shared_ptr<ForceParams> parse(ForceParseContext& ctx, const YAML::Node& n,
                                     const std::string& what) const override {
    auto p = std::make_shared<Params>();
    SceneReader& r = ctx.reader();
    if (r.require(n, "wheel", what)) {
      p->wheel = ctx.body(n["wheel"], what + " wheel");
      if (p->wheel == kGround) r.error(n["wheel"], what + ": the wheel cannot be the ground");
      if (p->wheel >= 0) check_wheel_joint(ctx, n["wheel"], what, p->wheel);
    }
    if (n["centre"] && p->wheel >= 0)
      p->centre_local = ctx.point(n["centre"], p->wheel, what + " centre").value_or(Vec3::Zero());
    if (r.require(n, "axis", what)) {
      const Vec3 a = r.vec3(n["axis"], what + " axis").value_or(Vec3::UnitY());
      if (a.norm() < 1e-12) r.error(n["axis"], what + ": axis must not be zero");
      else p->axis_local = a.normalized();
    }
    if (r.require(n, "radius", what)) p->radius = read_positive(r, n, "radius", what, "m");
    if (n["width"]) p->fiala.width = read_positive(r, n, "width", what, "m");
    if (r.require(n, "road", what)) {
      p->road = ctx.road(n["road"], what);
      if (p->road >= 0) p->road_model = ctx.model().roads[static_cast<size_t>(p->road)].road;
    }
    read_radial(r, n, what, p.get());
    read_slip(r, n, what, p.get());
    if (n["rolling_resistance"]) p->rolling_resistance = read_positive(r, n, "rolling_resistance", what, "", true);
    if (n["rolling_velocity"]) p->rolling_velocity = read_positive(r, n, "rolling_velocity", what, "rad/s");
    return p;
  }

  std::vector<ExprField> expressions(ForceParams&) const override { return {}; }
  std::vector<ElementState> states(const ForceParams& params) const override {
    return relaxation_states(static_cast<const Params&>(params));
  }
  const std::vector<std::string>& quantity_names() const override { return kQuantityNames; }

  std::unique_ptr<ForceInstance> compile(const ForceElement& f, const ExprScope&, ExprContext*) const override {
    return std::make_unique<Tire>(f.as<Params>());
  }

  void to_json(const ForceElement& f, const Model& m, nlohmann::json* out) const override {
    const Params& p = f.as<Params>();
    (*out)["draw"] = "none";
    (*out)["body1"] = m.body_name(p.wheel);
    (*out)["point1"] = {p.centre_local.x(), p.centre_local.y(), p.centre_local.z()};
    (*out)["axis"] = {p.axis_local.x(), p.axis_local.y(), p.axis_local.z()};
    (*out)["radius"] = p.radius;
    (*out)["width"] = p.fiala.width;
    (*out)["road"] = p.road >= 0 ? m.roads[static_cast<size_t>(p.road)].name : std::string();
  }
};

}  // namespace

const ForceKind& tire_kind() {
  static const TireKind kind;
  return kind;
}

}  // namespace gimbal
