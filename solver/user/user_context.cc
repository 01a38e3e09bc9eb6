#include "solver/user/user_context.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace gimbal {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

user::Vec3 to_user(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 from_user(const user::Vec3& v) { return Vec3(v.x, v.y, v.z); }

}  // namespace

user::Vec3 UserContext::gravity() const { return to_user(env_.model.gravity); }

// A handle that names no body reads NaN (the element's loads then fail the run, exit 3).
user::BodyState UserContext::body(user::Body b) const {
  user::BodyState s;
  if (!valid_body(b.index)) {
    s.r = s.v = s.omega = s.omega_local = {kNaN, kNaN, kNaN};
    return s;
  }
  const BodyKin& k = env_.bodies[b.index];
  s.r = to_user(k.r);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s.A.m[i][j] = k.A(i, j);
  for (int i = 0; i < 4; ++i) s.p[i] = k.p[i];
  s.v = to_user(k.rd);
  s.omega = to_user(env_.bodies.omega(b.index));
  s.omega_local = to_user(b.index < 0 ? Vec3::Zero() : k.omega_local());
  return s;
}

// r_P = r + A s', ṙ_P = ṙ + ω × A s'   ([P84] eq. 12)
user::PointState UserContext::point(user::Point p) const {
  user::PointState s;
  if (!valid_body(p.body.index)) {
    s.r = s.v = {kNaN, kNaN, kNaN};
    return s;
  }
  const BodyKin& k = env_.bodies[p.body.index];
  const Vec3 s_global = k.A * from_user(p.local);
  s.r = to_user(k.r + s_global);
  s.v = to_user(k.rd + env_.bodies.omega(p.body.index).cross(s_global));
  return s;
}

user::JointState UserContext::joint(user::Joint j) const {
  user::JointState s;
  if (j.index < 0 || j.index >= static_cast<int>(env_.model.joints.size())) {
    s.angle = s.angle_rate = s.displacement = s.velocity = kNaN;
    return s;
  }
  s.angle = env_.joints.angle(j.index);
  s.angle_rate = env_.joints.angle_rate(j.index);
  s.displacement = env_.joints.axial(j.index, &s.velocity);
  return s;
}

double UserContext::value(user::Expression e) const {
  if (e.index < 0 || e.index >= static_cast<int>(exprs_.size())) return kNaN;
  return exprs_[static_cast<size_t>(e.index)].evaluate();
}

double UserContext::table(user::Table t, double x) const {
  const auto& tables = env_.model.tables;
  if (t.index < 0 || t.index >= static_cast<int>(tables.size()) || !tables[static_cast<size_t>(t.index)].curve)
    return kNaN;
  return tables[static_cast<size_t>(t.index)].curve->value(x);
}

double UserContext::table(user::Table t, double x, double y) const {
  const auto& tables = env_.model.tables;
  if (t.index < 0 || t.index >= static_cast<int>(tables.size()) || !tables[static_cast<size_t>(t.index)].grid)
    return kNaN;
  return tables[static_cast<size_t>(t.index)].grid->value(x, y);
}

// NaN where there is no such state, or no state vector (an evaluation of the loads alone)
double UserContext::state(int k) const { return states_ && k >= 0 && k < num_states_ ? states_[k] : kNaN; }

// Loads on the ground (the accumulator drops them) or on a handle that names no body are dropped.
bool UserLoads::finite(const user::Vec3& v, const char* what, int body) {
  if (std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)) return true;
  if (non_finite_.empty()) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s [%g, %g, %g] on body '", what, v.x, v.y, v.z);
    non_finite_ = buf + env_.model.body_name(body) + "'";
  }
  return false;
}

void UserLoads::force(user::Point at, user::Vec3 F) {
  if (at.body.index < 0 || at.body.index >= env_.bodies.num_bodies()) return;
  if (!finite(F, "force", at.body.index) || !finite(at.local, "point of application", at.body.index)) return;
  acc_.add_point_force(at.body.index, from_user(at.local), from_user(F));
}

void UserLoads::couple(user::Body on, user::Vec3 n) {
  if (on.index < 0 || on.index >= env_.bodies.num_bodies()) return;
  if (!finite(n, "couple", on.index)) return;
  acc_.add_couple(on.index, from_user(n));
}

}  // namespace gimbal
