#include "solver/forces/aerodynamic.h"

#include <cmath>
#include <limits>

#include "solver/models/aero.h"
#include "solver/models/atmosphere.h"

namespace gimbal {

namespace {

using Params = AerodynamicParams;

const char* const kCoefficientKeys[6] = {"drag", "lift", "side", "roll", "pitch", "yaw"};

// Quantities q(element): the flow at the point now, and the loads of the last force evaluation.
enum Quantity { kAlpha, kBeta, kMach, kDynamicPressure, kDensity, kAirspeed, kAltitude, kDrag, kLift, kSide };
const std::vector<std::string> kQuantityNames = {"alpha", "beta",     "mach",     "dynamic_pressure", "density",
                                                 "airspeed", "altitude", "drag", "lift", "side"};

class Aerodynamic : public ForceInstance {
 public:
  Aerodynamic(const Params& p, const ExprScope& scope, ExprContext* ctx)
      : p_(p),
        coefficient_{{p.coefficient[0], scope, ctx}, {p.coefficient[1], scope, ctx}, {p.coefficient[2], scope, ctx},
                     {p.coefficient[3], scope, ctx}, {p.coefficient[4], scope, ctx}, {p.coefficient[5], scope, ctx}},
        wind_{{p.wind[0], scope, ctx}, {p.wind[1], scope, ctx}, {p.wind[2], scope, ctx}},
        density_(p.density, scope, ctx), speed_of_sound_(p.speed_of_sound, scope, ctx) {}

  // F = A A_a q S (C_D e_D + C_L e_L + C_Y e_Y) at P, M = A A_a q S c (C_l, C_m, C_n)
  // (models/aero.h; docs/method.md §6.5)
  void add_loads(const ForceEnv& env, ForceAccumulator* acc) override {
    const Flow f = flow(env);
    ExprContext* ctx = env.ctx;
    ctx->alpha = f.air.alpha;
    ctx->beta = f.air.beta;
    ctx->mach = f.air.mach;
    models::AeroCoefficients c;
    c.drag = coefficient_[0].evaluate();
    c.lift = coefficient_[1].evaluate();
    c.side = coefficient_[2].evaluate();
    c.moment = Vec3(coefficient_[3].evaluate(), coefficient_[4].evaluate(), coefficient_[5].evaluate());
    const models::AeroLoad load = models::aero_load(f.air, c, p_.area, p_.chord);
    const double qS = f.air.dynamic_pressure * p_.area;
    last_drag_ = qS * c.drag;
    last_lift_ = qS * c.lift;
    last_side_ = qS * c.side;
    const Mat3 A_global = env.bodies[p_.body].A * p_.A_element;
    acc->add_point_force(p_.body, p_.point_local, A_global * load.force);
    acc->add_couple(p_.body, A_global * load.moment);
  }

  double quantity(int q, const ForceEnv& env) const override {
    switch (q) {
      case kDrag: return last_drag_;
      case kLift: return last_lift_;
      case kSide: return last_side_;
      default: break;
    }
    const Flow f = flow(env);
    switch (q) {
      case kAlpha: return f.air.alpha;
      case kBeta: return f.air.beta;
      case kMach: return f.air.mach;
      case kDynamicPressure: return f.air.dynamic_pressure;
      case kDensity: return f.density;
      case kAirspeed: return f.air.speed;
      case kAltitude: return f.altitude;
      default: return std::numeric_limits<double>::quiet_NaN();
    }
  }

 private:
  struct Flow {
    models::AeroFlow air;
    double density = 0, altitude = 0;
  };

  // v_rel = wind − (ṙ + ω × A s̄'), in element axes; ρ and a at z = z_origin + upᵀ r_P.
  Flow flow(const ForceEnv& env) const {
    const BodyKin& b = env.bodies[p_.body];
    const Vec3 s = b.A * p_.point_local;
    const Vec3 v_P = b.rd + env.bodies.omega(p_.body).cross(s);
    const Vec3 wind(wind_[0].evaluate(), wind_[1].evaluate(), wind_[2].evaluate());
    const Vec3 v_rel_element = (b.A * p_.A_element).transpose() * (wind - v_P);
    Flow f;
    f.altitude = p_.origin_altitude + p_.up.dot(b.r + s);
    double a = 0;
    if (p_.standard_atmosphere) {
      const models::AtmosphereState air = models::atmosphere_1976(f.altitude);
      f.density = air.density;
      a = air.speed_of_sound;
    } else {
      f.density = density_.evaluate();
      a = speed_of_sound_.evaluate();
    }
    f.air = models::aero_flow(v_rel_element, f.density, a);
    return f;
  }

  const Params& p_;
  CompiledExpr coefficient_[6], wind_[3], density_, speed_of_sound_;
  double last_drag_ = 0, last_lift_ = 0, last_side_ = 0;
};

// The element axes: x_a along chord_axis, z_a = lift_axis with its x_a part removed.
bool element_axes(SceneReader& r, const YAML::Node& n, const std::string& what, Mat3* A) {
  Vec3 x = Vec3::UnitX(), z = Vec3::UnitZ();
  if (n["chord_axis"]) x = r.vec3(n["chord_axis"], what + " chord_axis").value_or(x);
  if (n["lift_axis"]) z = r.vec3(n["lift_axis"], what + " lift_axis").value_or(z);
  if (x.norm() < 1e-12) {
    r.error(n["chord_axis"], what + ": chord_axis must not be zero");
    return false;
  }
  x.normalize();
  z -= z.dot(x) * x;
  if (z.norm() < 1e-9) {
    r.error(n["lift_axis"] ? n["lift_axis"] : n, what + ": lift_axis must not be parallel to chord_axis");
    return false;
  }
  z.normalize();
  A->col(0) = x;
  A->col(1) = z.cross(x);
  A->col(2) = z;
  return true;
}

void read_coefficients(ForceParseContext& ctx, const YAML::Node& n, const std::string& what, Params* p) {
  SceneReader& r = ctx.reader();
  for (auto& e : p->coefficient) e = Expr::constant(0);
  if (!r.require(n, "coefficients", what)) return;
  const YAML::Node c = n["coefficients"];
  const std::string cw = what + " coefficients";
  if (!r.check_map(c, cw, {"drag", "lift", "side", "roll", "pitch", "yaw"})) return;
  bool any_moment = false;
  for (int k = 0; k < 6; ++k) {
    p->coefficient[k] = ctx.expr_or(c, kCoefficientKeys[k], cw, 0);
    if (k >= 3 && c[kCoefficientKeys[k]]) any_moment = true;
  }
  if (any_moment && !n["chord"])
    r.error(c, what + ": moment coefficients (roll, pitch, yaw) need the reference length chord (m)");
}

void read_air(ForceParseContext& ctx, const YAML::Node& n, const std::string& what, Params* p) {
  SceneReader& r = ctx.reader();
  p->density = Expr::constant(0);
  p->speed_of_sound = Expr::constant(0);
  if (n["atmosphere"]) {
    const auto a = r.string(n["atmosphere"], what + " atmosphere");
    if (a && *a != "usa1976")
      r.error(n["atmosphere"], what + ": atmosphere must be 'usa1976' (or give density instead), got '" + *a + "'");
  }
  if (n["density"]) {
    if (n["atmosphere"]) r.error(n["density"], what + ": give atmosphere or density, not both");
    p->standard_atmosphere = false;
    p->density = ctx.expr_or(n, "density", what, 0);
    p->speed_of_sound = ctx.expr_or(n, "speed_of_sound", what, 0);
  } else if (n["speed_of_sound"]) {
    r.error(n["speed_of_sound"], what + ": speed_of_sound goes with density (the atmosphere has its own)");
  }
  if (n["origin_altitude"]) p->origin_altitude = r.number(n["origin_altitude"], what + " origin_altitude").value_or(0);
  const Vec3& g = ctx.model().gravity;
  p->up = g.norm() > 0 ? Vec3(-g.normalized()) : Vec3::UnitZ();
  for (auto& e : p->wind) e = Expr::constant(0);
  if (const YAML::Node w = n["wind"]) {
    if (!w.IsSequence() || w.size() != 3) r.error(w, what + ": wind: expected [wx, wy, wz] (m/s, global)");
    else
      for (int k = 0; k < 3; ++k) p->wind[k] = r.expr(w[k], what + " wind").value_or(Expr::constant(0));
  }
}

class AerodynamicKind : public ForceKind {
 public:
  std::vector<std::string> keys() const override {
    return {"body", "point", "area", "chord", "chord_axis", "lift_axis", "coefficients", "atmosphere",
            "density", "speed_of_sound", "origin_altitude", "wind"};
  }

  std::shared_ptr<ForceParams> parse(ForceParseContext& ctx, const YAML::Node& n,
                                     const std::string& what) const override {
    auto p = std::make_shared<Params>();
    SceneReader& r = ctx.reader();
    if (r.require(n, "body", what)) {
      p->body = ctx.body(n["body"], what + " body");
      if (p->body == kGround) r.error(n["body"], what + ": an aerodynamic element cannot act on the ground");
    }
    if (n["point"] && p->body >= 0)
      p->point_local = ctx.point(n["point"], p->body, what + " point").value_or(Vec3::Zero());
    if (r.require(n, "area", what)) {
      p->area = r.number(n["area"], what + " area").value_or(0);
      if (!(p->area > 0)) r.error(n["area"], what + ": area must be > 0 (m², the reference area S)");
    }
    if (n["chord"]) {
      p->chord = r.number(n["chord"], what + " chord").value_or(0);
      if (!(p->chord > 0)) r.error(n["chord"], what + ": chord must be > 0 (m, the moments' reference length)");
    }
    element_axes(r, n, what, &p->A_element);
    read_coefficients(ctx, n, what, p.get());
    read_air(ctx, n, what, p.get());
    return p;
  }

  std::vector<ExprField> expressions(ForceParams& params) const override {
    auto& p = static_cast<Params&>(params);
    const unsigned coeff = kVarT | kVarMeasures | kVarAero, vars = kVarT | kVarMeasures;
    std::vector<ExprField> out;
    for (int k = 0; k < 6; ++k) out.push_back({&p.coefficient[k], std::string("coefficients ") + kCoefficientKeys[k], coeff});
    for (auto& w : p.wind) out.push_back({&w, "wind", vars});
    out.push_back({&p.density, "density", vars});
    out.push_back({&p.speed_of_sound, "speed_of_sound", vars});
    return out;
  }

  const std::vector<std::string>& quantity_names() const override { return kQuantityNames; }

  std::unique_ptr<ForceInstance> compile(const ForceElement& f, const ExprScope& scope,
                                         ExprContext* ctx) const override {
    return std::make_unique<Aerodynamic>(f.as<Params>(), scope, ctx);
  }

  void to_json(const ForceElement& f, const Model& m, nlohmann::json* out) const override {
    const Params& p = f.as<Params>();
    (*out)["draw"] = "none";
    (*out)["body1"] = m.body_name(p.body);
    (*out)["point1"] = {p.point_local.x(), p.point_local.y(), p.point_local.z()};
    (*out)["area"] = p.area;
  }
};

}  // namespace

const ForceKind& aerodynamic_kind() {
  static const AerodynamicKind kind;
  return kind;
}

}  // namespace gimbal
