#pragma once
// Builds Models in C++ for tests that should not depend on the scene reader: bodies and joints
// with the frame conventions of docs/scene_format.md (one global joint frame at t = 0 for both
// bodies, so relative angles start at 0).
#include <string>

#include <gtest/gtest.h>

#include "common/math/euler_params.h"
#include "solver/constraints/joint_kinds.h"
#include "solver/model/model.h"

namespace gimbal::test {

inline int add_body(Model* m, const std::string& name, double mass, const Vec3& J_principal,
                    const Vec3& r0, const Vec4& p0 = Vec4(1, 0, 0, 0), const Vec3& v0 = Vec3::Zero(),
                    const Vec3& w0 = Vec3::Zero()) {
  Body b;
  b.name = name;
  b.mass = mass;
  b.J_local = J_principal.asDiagonal();
  b.r0 = r0;
  b.p0 = p0;
  b.v0 = v0;
  b.w0 = w0;
  b.loc.file = "test";
  m->bodies.push_back(b);
  return static_cast<int>(m->bodies.size()) - 1;
}

inline void pose(const Model& m, int b, Vec3* r, Mat3* A) {
  if (b < 0) { *r = Vec3::Zero(); *A = Mat3::Identity(); return; }
  *r = m.bodies[b].r0;
  *A = rotation_matrix(m.bodies[b].p0.normalized());
}

// A joint at global point `at` with global axis `axis` (universal: axis for body1, axis2 for body2).
inline int add_joint(Model* m, const std::string& name, const std::string& type, int bi, int bj,
                     const Vec3& at, const Vec3& axis = Vec3::UnitZ(), const Vec3& axis2 = Vec3::UnitX()) {
  Joint j;
  j.name = name;
  j.type = type;
  j.kind = find_joint_kind(type);
  j.body_i = bi;
  j.body_j = bj;
  j.loc.file = "test";
  Vec3 ri, rj;
  Mat3 Ai, Aj;
  pose(*m, bi, &ri, &Ai);
  pose(*m, bj, &rj, &Aj);
  Mat3 Ci = frame_from_axis(axis), Cj = Ci;
  if (type == "universal") {
    const Vec3 h1 = axis.normalized(), h2 = axis2.normalized();
    Ci << h2, h1.cross(h2), h1;
    Cj << h1, h2.cross(h1), h2;
  }
  j.frame_i.s_local = Ai.transpose() * (at - ri);
  j.frame_j.s_local = Aj.transpose() * (at - rj);
  j.frame_i.C_local = Ai.transpose() * Ci;
  j.frame_j.C_local = Aj.transpose() * Cj;
  m->joints.push_back(j);
  return static_cast<int>(m->joints.size()) - 1;
}

// The value of a scene parameter of a loaded model (a test failure when it has none).
inline double parameter(const Model& m, const std::string& name) {
  for (const auto& p : m.parameters)
    if (p.first == name) return p.second;
  ADD_FAILURE() << "no parameter " << name;
  return 0;
}

}  // namespace gimbal::test
