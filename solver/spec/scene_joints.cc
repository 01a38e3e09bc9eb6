#include <cmath>

#include "common/math/euler_params.h"
#include "solver/constraints/joint_kinds.h"
#include "solver/spec/scene_loader.h"

namespace gimbal::spec {

void Loader::read_joint(const YAML::Node& n) {
  const std::string name = element_name(n, "joint", m_.joints.size(), joint_names_);
  const std::string what = quoted("joint", name);
  Joint j;
  j.name = name;
  j.loc = r_.loc(n);
  joint_names_.push_back(name);
  if (!r_.check_map(n, what, {"name", "type", "body1", "body2", "at", "point1", "point2", "axis", "axis1",
                              "axis2", "drive", "pitch", "distance", "friction"})) {
    m_.joints.push_back(j);
    return;
  }
  bool ok = true;
  const JointKindInfo* kind = nullptr;
  if (r_.require(n, "type", what)) {
    if (const auto t = r_.string(n["type"], what + " type")) {
      j.type = *t;
      j.kind = find_joint_kind(*t);
      if (j.kind < 0) {
        std::string list;
        for (const auto& k : joint_kind_names()) list += (list.empty() ? "" : ", ") + k;
        r_.error(n["type"], what + ": type '" + *t + "' is not one of: " + list +
                                did_you_mean(*t, joint_kind_names()));
      } else {
        kind = &joint_kinds()[static_cast<size_t>(j.kind)];
      }
    }
  }
  ok = ok && kind;
  if (r_.require(n, "body1", what)) j.body_i = body_ref(n["body1"], what + " body1");
  else ok = false;
  if (r_.require(n, "body2", what)) j.body_j = body_ref(n["body2"], what + " body2");
  else ok = false;
  if (j.body_i == -2 || j.body_j == -2) ok = false;
  if (ok && j.body_i == j.body_j)
    r_.error(n["body2"], what + ": body1 and body2 are the same body '" + n["body2"].Scalar() + "'");
  if (!ok) {
    m_.joints.push_back(j);
    return;
  }
  const Pose pi = pose_of(m_, j.body_i), pj = pose_of(m_, j.body_j);
  read_joint_points(n, what, *kind, pi, pj, &j);
  read_joint_axes(n, what, *kind, pi, pj, &j);
  read_joint_parameters(n, what, *kind, pi, pj, &j);
  m_.joints.push_back(j);
  if (n["friction"]) read_joint_friction_element(n["friction"], what);
}

// The joint point on each body: `at` (global, t = 0) or point1/point2 (one given: the other
// body's point coincides with it at t = 0).
void Loader::read_joint_points(const YAML::Node& n, const std::string& what, const JointKindInfo& kind, const Pose& pi,
                               const Pose& pj, Joint* j) {
  const bool two_points = kind.two_points;
  if (n["at"] && (n["point1"] || n["point2"]))
    r_.error(n["at"], what + ": give either 'at' or 'point1'/'point2', not both");
  if (two_points && n["at"])
    r_.error(n["at"], what + ": a " + j->type + " joint connects two distinct points: give point1 and point2");
  if (n["at"]) {
    if (const auto at = r_.vec3(n["at"], what + " at")) {
      j->frame_i.s_local = pi.A.transpose() * (*at - pi.r);
      j->frame_j.s_local = pj.A.transpose() * (*at - pj.r);
    }
  } else if (n["point1"] || n["point2"]) {
    std::optional<Vec3> s1, s2;
    if (n["point1"]) s1 = point_ref(n["point1"], j->body_i, what + " point1");
    if (n["point2"]) s2 = point_ref(n["point2"], j->body_j, what + " point2");
    if (two_points && (!n["point1"] || !n["point2"]))
      r_.error(n, what + ": a " + j->type + " joint needs both point1 and point2");
    // One point given: the other body's point coincides with it at t = 0.
    if (s1 && !n["point2"]) s2 = pj.A.transpose() * (pi.r + pi.A * *s1 - pj.r);
    if (s2 && !n["point1"]) s1 = pi.A.transpose() * (pj.r + pj.A * *s2 - pi.r);
    if (s1) j->frame_i.s_local = *s1;
    if (s2) j->frame_j.s_local = *s2;
  } else {
    r_.error(n, what + ": missing the joint point: give 'at: [x, y, z]' (global, t = 0) or point1/point2");
  }
}

// The joint frames: from `axis` (h along it), or from axis1/axis2 of a universal joint.
void Loader::read_joint_axes(const YAML::Node& n, const std::string& what, const JointKindInfo& kind, const Pose& pi,
                             const Pose& pj, Joint* j) {
  const bool needs_axis = kind.drivable_angle || kind.drivable_translation || j->type == "screw";
  if (kind.two_axes) {
    if (n["axis"]) r_.error(n["axis"], what + ": a " + j->type + " joint has axis1 and axis2, not axis");
    std::optional<Vec3> a1, a2;
    if (r_.require(n, "axis1", what)) a1 = read_axis(r_, n["axis1"], what + " axis1");
    if (r_.require(n, "axis2", what)) a2 = read_axis(r_, n["axis2"], what + " axis2");
    if (a1 && a2) {
      if (std::abs(a1->dot(*a2)) > 1e-6) {
        r_.error(n["axis2"], what + ": axis1 and axis2 must be perpendicular (cosine of their angle is " +
                                 num(a1->dot(*a2)) + ")");
      } else {
        Mat3 Ci, Cj;
        const Vec3 f1 = (*a2 - a2->dot(*a1) * *a1).normalized();
        Ci << f1, a1->cross(f1), *a1;
        const Vec3 f2 = (*a1 - a1->dot(*a2) * *a2).normalized();
        Cj << f2, a2->cross(f2), *a2;
        j->frame_i.C_local = pi.A.transpose() * Ci;
        j->frame_j.C_local = pj.A.transpose() * Cj;
      }
    }
  } else {
    if (n["axis1"]) r_.error(n["axis1"], what + ": axis1/axis2 are for universal joints; use axis");
    if (n["axis2"]) r_.error(n["axis2"], what + ": axis1/axis2 are for universal joints; use axis");
    std::optional<Vec3> a;
    if (n["axis"]) a = read_axis(r_, n["axis"], what + " axis");
    else if (needs_axis) r_.error(n, what + ": missing required key 'axis' (the joint axis, global, t = 0)");
    const Mat3 C = frame_from_axis(a.value_or(Vec3::UnitZ()));
    j->frame_i.C_local = pi.A.transpose() * C;
    j->frame_j.C_local = pj.A.transpose() * C;
  }
}

// drive (drivable kinds), pitch (screw), distance (two-point kinds: from the points at t = 0
// unless given).
void Loader::read_joint_parameters(const YAML::Node& n, const std::string& what, const JointKindInfo& kind, const Pose& pi,
                                   const Pose& pj, Joint* j) {
  const bool two_points = kind.two_points;
  if (n["drive"]) {
    if (!kind.drivable_angle && !kind.drivable_translation) {
      r_.error(n["drive"], what + ": a " + j->type + " joint cannot be driven (drivable: revolute, cylindrical, "
                                  "translational)");
    } else if (const auto e = r_.expr(n["drive"], what + " drive", kind.drivable_angle)) {
      j->has_drive = true;
      j->drive = *e;
    }
  }
  if (j->type == "screw") {
    if (r_.require(n, "pitch", what)) {
      if (const auto p = r_.number(n["pitch"], what + " pitch")) {
        if (*p == 0) r_.error(n["pitch"], what + ": pitch must be non-zero (m per turn)");
        j->pitch = *p;
      }
    }
  } else if (n["pitch"]) {
    r_.error(n["pitch"], what + ": pitch is only for screw joints");
  }
  if (two_points) {
    j->distance = ((pj.r + pj.A * j->frame_j.s_local) - (pi.r + pi.A * j->frame_i.s_local)).norm();
    if (n["distance"]) {
      if (const auto d = r_.number(n["distance"], what + " distance")) {
        if (*d <= 0) r_.error(n["distance"], what + ": distance must be > 0");
        j->distance = *d;
      }
    } else if (j->distance < 1e-12 && n["point1"] && n["point2"]) {
      r_.error(n, what + ": the points are coincident at t = 0; give distance: explicitly");
    }
  } else if (n["distance"]) {
    r_.error(n["distance"], what + ": distance is only for distance joints");
  }
}

}  // namespace gimbal::spec
