#include "render/ground.h"

#include <algorithm>
#include <cmath>

namespace gimbal::render {
namespace {

// Body b's farthest geometry point from its body point s.
double reach(const std::vector<Vec3>& points, const Vec3& s) {
  double r = 0;
  for (const Vec3& q : points) r = std::max(r, (q - s).norm());
  return r;
}

// A body held within distance rho of ground point g at its body point `anchor`.
struct Tie {
  bool bounded = false;
  Vec3 g = Vec3::Zero(), anchor = Vec3::Zero();
  double rho = 0, radius = 0;   // radius: rho + the body's reach from its anchor (the sphere)
};

}  // namespace

GroundPlacement place_ground(const RunData& run, const std::vector<std::vector<Vec3>>& pts,
                             const std::vector<Vec3>& fixed, const PoseTable& initial, double floor) {
  const Vec3 up = run.up.normalized();
  const size_t n = run.bodies.size();
  std::vector<Tie> tie(n);
  struct Edge { int a, b; Vec3 sa, sb; double length; };
  std::vector<Edge> edges;
  for (const JointSpec& j : run.joints) {
    if (!joint_bounds_distance(j.type)) continue;
    const int a = run.body_index(j.body1), b = run.body_index(j.body2);
    double length = 0;   // a distance joint keeps its initial distance
    if (j.type == "distance") length = (initial.pose(a, 0).apply(j.point1) - initial.pose(b, 0).apply(j.point2)).norm();
    edges.push_back({a, b, j.point1, j.point2, length});
    edges.push_back({b, a, j.point2, j.point1, length});
  }
  // Relaxation over the joint graph (at most n rounds): the smallest sphere found for each body.
  for (size_t round = 0; round <= n; ++round) {
    bool changed = false;
    for (const Edge& e : edges) {
      if (e.b < 0) continue;
      Tie t;
      t.bounded = true;
      t.anchor = e.sb;
      if (e.a < 0) {
        t.g = e.sa;   // a ground point, global
        t.rho = e.length;
      } else {
        const Tie& from = tie[size_t(e.a)];
        if (!from.bounded) continue;
        t.g = from.g;
        t.rho = from.rho + (e.sa - from.anchor).norm() + e.length;
      }
      t.radius = t.rho + reach(pts[size_t(e.b)], t.anchor);
      Tie& cur = tie[size_t(e.b)];
      if (!cur.bounded || t.radius < cur.radius - 1e-12 * (1 + t.radius)) {
        cur = t;
        changed = true;
      }
    }
    if (!changed) break;
  }

  GroundPlacement out;
  double lowest = 1e300;
  auto add_point = [&](const Vec3& p) {
    out.envelope.add(p);
    lowest = std::min(lowest, p.dot(up));
  };
  for (const Vec3& p : fixed) add_point(p);
  for (size_t b = 0; b < n; ++b) {
    if (tie[b].bounded) {
      out.envelope.add(tie[b].g - Vec3::Constant(tie[b].radius));
      out.envelope.add(tie[b].g + Vec3::Constant(tie[b].radius));
      lowest = std::min(lowest, tie[b].g.dot(up) - tie[b].radius);
    } else {
      const Pose p0 = initial.pose(int(b), 0);
      for (const Vec3& s : pts[b]) add_point(p0.apply(s));
    }
  }
  if (out.envelope.empty()) {
    add_point(Vec3::Constant(-0.5));
    add_point(Vec3::Constant(0.5));
  }
  out.scale = std::max((out.envelope.hi - out.envelope.lo).norm(), 1e-6);
  lowest = std::min(lowest, floor);   // a road's height only: its extent stays out of the envelope
  out.height = lowest - 2e-3 * out.scale;   // just under: what rests on the ground does not z-fight
  out.envelope.add(out.envelope.centre() + up * (out.height - out.envelope.centre().dot(up)));
  return out;
}

}  // namespace gimbal::render
