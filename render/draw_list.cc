#include "render/draw_list.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "common/math/euler_params.h"

namespace gimbal::render {
namespace {

const glm::vec4 kNeutral(0.62f, 0.64f, 0.67f, 1.0f);     // bodies drawn as their equivalent box
const glm::vec4 kSpring(0.55f, 0.57f, 0.60f, 1.0f);
const glm::vec4 kString(0.15f, 0.15f, 0.17f, 1.0f);
const glm::vec4 kJoint(0.12f, 0.12f, 0.14f, 1.0f);
const glm::vec4 kArrow(0.85f, 0.22f, 0.12f, 1.0f);

glm::vec4 to_color(const Rgba& c) { return glm::vec4(float(c[0]), float(c[1]), float(c[2]), float(c[3])); }

// The transform of a unit primitive making it the visual `v` (scale then place in the body).
bool visual_transform(const VisualSpec& v, MeshLibrary& meshes, int& mesh, glm::mat4& local) {
  Vec3 s = Vec3::Ones();
  if (v.shape == "box") { mesh = MeshLibrary::kBox; s = v.size; }
  else if (v.shape == "sphere") { mesh = MeshLibrary::kSphere; s = Vec3::Constant(v.radius); }
  else if (v.shape == "ellipsoid") { mesh = MeshLibrary::kSphere; s = v.size; }
  else if (v.shape == "cylinder") { mesh = MeshLibrary::kCylinder; s = Vec3(v.radius, v.radius, v.length); }
  else if (v.shape == "cone") { mesh = MeshLibrary::kCone; s = Vec3(v.radius, v.radius, v.length); }
  else if (v.shape == "helix") {  // built at size: a scaled unit coil would flatten its wire
    TriMesh coil;
    build_helix(coil, float(v.radius), float(v.length), 0.12f * float(v.radius));
    mesh = meshes.add(std::move(coil));
  }
  else if (v.shape == "line") {
    mesh = MeshLibrary::kCylinder;
    const double r = v.radius > 0 ? v.radius : std::max(0.004 * v.length, 1e-4);
    s = Vec3(r, r, v.length);
  }
  else if (v.shape == "plane") { mesh = MeshLibrary::kPlane; s = Vec3(v.size.x(), v.size.y(), 1); }
  else if (v.shape == "capsule") { mesh = meshes.capsule(float(v.radius), float(v.length)); }
  else if (v.shape == "mesh") { mesh = meshes.file(v.file); s = v.scale; }
  else return false;
  local = to_glm(v.position, rotation_matrix(v.orientation)) *
          glm::scale(glm::mat4(1.0f), glm::vec3(float(s.x()), float(s.y()), float(s.z())));
  return true;
}

Vec3 corner(const glm::vec3& lo, const glm::vec3& hi, int k) {
  return Vec3((k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z);
}

// The world box of a unit mesh under `model`.
void add_box(Bounds& b, const TriMesh& mesh, const glm::mat4& model) {
  glm::vec3 lo, hi;
  mesh.bounds(lo, hi);
  for (int k = 0; k < 8; ++k) {
    const Vec3 c = corner(lo, hi, k);
    const glm::vec4 w = model * glm::vec4(float(c.x()), float(c.y()), float(c.z()), 1.0f);
    b.add(Vec3(w.x, w.y, w.z));
  }
}

// Place a unit z-aligned primitive between points a and b with radius r.
glm::mat4 segment_transform(const Vec3& a, const Vec3& b, double r) {
  const Vec3 d = b - a;
  const double len = d.norm();
  const Mat3 R = len > 1e-12 ? frame_from_axis(d / len) : Mat3::Identity();
  return to_glm(0.5 * (a + b), R) * glm::scale(glm::mat4(1.0f), glm::vec3(float(r), float(r), float(len)));
}

}  // namespace

glm::vec4 palette_color(int i) {
  // Blue, orange, green, red, purple, yellow-brown, teal: distinct hue and lightness.
  static const glm::vec4 kPalette[] = {
      {0.20f, 0.42f, 0.72f, 1}, {0.93f, 0.55f, 0.17f, 1}, {0.30f, 0.65f, 0.33f, 1}, {0.78f, 0.22f, 0.22f, 1},
      {0.52f, 0.38f, 0.70f, 1}, {0.70f, 0.58f, 0.28f, 1}, {0.22f, 0.62f, 0.65f, 1}};
  return kPalette[i % 7];
}

glm::mat4 to_glm(const Vec3& r, const Mat3& A) {
  glm::mat4 m(1.0f);
  for (int c = 0; c < 3; ++c)
    for (int rr = 0; rr < 3; ++rr) m[c][rr] = float(A(rr, c));
  m[3] = glm::vec4(float(r.x()), float(r.y()), float(r.z()), 1.0f);
  return m;
}

void SceneBuilder::add_parts(const std::vector<VisualSpec>& visuals, std::vector<Part>& out,
                             const glm::vec4& fallback) {
  for (const auto& v : visuals) {
    Part p;
    if (!visual_transform(v, *meshes_, p.mesh, p.local)) continue;
    p.color = v.has_color ? to_color(v.color) : fallback;
    const TriMesh& m = meshes_->mesh(p.mesh);
    p.cull = m.closed && glm::determinant(glm::mat3(p.local)) > 0;
    out.push_back(p);
  }
}

SceneBuilder::SceneBuilder(const RunData& run, MeshLibrary& meshes, const SceneOptions& options)
    : run_(&run), meshes_(&meshes), options_(options), poses_(run) {
  for (size_t b = 0; b < run.bodies.size(); ++b) {
    const BodySpec& body = run.bodies[b];
    std::vector<Part> parts;
    add_parts(body.visuals, parts, palette_color(int(b)));
    if (body.visuals.empty()) {
      const Vec3 box = body.equivalent_box.minCoeff() > 0 ? body.equivalent_box : Vec3::Constant(0.1);
      parts.push_back({MeshLibrary::kBox,
                       glm::scale(glm::mat4(1.0f), glm::vec3(float(box.x()), float(box.y()), float(box.z()))),
                       kNeutral, true});
    }
    body_parts_.push_back(std::move(parts));
  }
  add_parts(run.ground_visuals, ground_parts_, kNeutral);

  // Motion bounds: bodies and flexible bodies over all frames (planes on the ground excluded).
  const int frames = run.frames();
  for (int f = 0; f < frames; ++f) {
    for (size_t b = 0; b < body_parts_.size(); ++b) {
      const Pose p = poses_.pose(int(b), f);
      const glm::mat4 body = to_glm(p.r, p.A);
      for (const Part& part : body_parts_[b])
        if (part.mesh != MeshLibrary::kPlane) add_box(bounds_, meshes_->mesh(part.mesh), body * part.local);
    }
    for (size_t k = 0; k < run.flexible.size(); ++k)
      for (size_t n = 0; n < run.flexible[k].nodes.size(); ++n) bounds_.add(flex_node(int(k), int(n), f));
  }
  for (const Part& part : ground_parts_)
    if (part.mesh != MeshLibrary::kPlane) add_box(bounds_, meshes_->mesh(part.mesh), part.local);
  if (bounds_.empty()) { bounds_.add(Vec3::Constant(-0.5)); bounds_.add(Vec3::Constant(0.5)); }
  size_ = std::max((bounds_.hi - bounds_.lo).norm(), 1e-6);
  marker_ = 0.012 * size_;

  // Springs (helices), strings and distance joints (lines).
  // Force elements by their drawing (forces[].draw, or their type in older run directories).
  for (const ForceSpec& f : run.forces) {
    if (f.draw == ForceDraw::kNone) continue;
    const bool line = f.draw == ForceDraw::kLine;
    const glm::vec4 colour = f.color ? to_color(*f.color) : line ? kString : kSpring;
    Spring s{run.body_index(f.body1), run.body_index(f.body2), f.point1, f.point2, 0.f, 0.f, line,
             colour, line ? int(MeshLibrary::kCylinder) : meshes.add(make_helix())};
    const Vec3 a = poses_.pose(s.body1, 0).apply(s.p1), b = poses_.pose(s.body2, 0).apply(s.p2);
    const double l0 = std::max((b - a).norm(), 1e-3 * size_);
    s.radius = float(f.radius > 0 ? f.radius : (line ? 0.003 * size_ : std::clamp(0.12 * l0, 0.01 * size_, 0.035 * size_)));
    s.turns = float(f.turns > 0 ? f.turns : 8);
    springs_.push_back(s);
  }
  for (const JointSpec& j : run.joints) {
    if (j.type != "distance") continue;
    springs_.push_back({run.body_index(j.body1), run.body_index(j.body2), j.point1, j.point2,
                        float(0.003 * size_), 0.f, true, kString, MeshLibrary::kCylinder});
  }
  for (const Spring& s : springs_) {
    for (int f = 0; f < frames; ++f) {
      bounds_.add(poses_.pose(s.body1, f).apply(s.p1));
      bounds_.add(poses_.pose(s.body2, f).apply(s.p2));
    }
  }

  // Reaction arrows from outputs.csv <joint>.fx .fy .fz.
  if (options_.show_forces && run.outputs) {
    double fmax = 0;
    for (const JointSpec& j : run.joints) {
      const int c = run.outputs->find(j.name + ".fx");
      if (c < 0 || run.outputs->find(j.name + ".fy") != c + 1 || run.outputs->find(j.name + ".fz") != c + 2) continue;
      arrows_.push_back({run.body_index(j.body2), j.point2, c});
      for (int r = 0; r < run.outputs->rows; ++r)
        fmax = std::max(fmax, Vec3(run.outputs->at(r, c), run.outputs->at(r, c + 1), run.outputs->at(r, c + 2)).norm());
    }
    arrow_scale_ = fmax > 0 ? 0.25 * size_ / fmax : 0;
  }

  // Trails: the whole path of each point, once.
  if (options_.trails) {
    for (const TrailSpec& t : run.trails) {
      Trail tr;
      tr.color = to_color(t.color);
      for (int f = 0; f < frames; ++f) {
        const Vec3 p = poses_.pose(t.body, f).apply(t.point);
        tr.points.emplace_back(float(p.x()), float(p.y()), float(p.z()));
      }
      trails_.push_back(std::move(tr));
    }
  }

  double lowest = 1e300;
  for (int k = 0; k < 8; ++k) {
    const Vec3 c((k & 1) ? bounds_.hi.x() : bounds_.lo.x(), (k & 2) ? bounds_.hi.y() : bounds_.lo.y(),
                 (k & 4) ? bounds_.hi.z() : bounds_.lo.z());
    lowest = std::min(lowest, c.dot(run.up));
  }
  ground_height_ = lowest - 1e-3 * size_;
}

Vec3 SceneBuilder::flex_node(int k, int n, int frame) const {
  const FlexSpec& f = run_->flexible[k];
  Vec3 s = f.nodes[n];
  for (size_t m = 0; m < f.modes.size(); ++m) s += options_.magnify * poses_.modal(k, int(m), frame) * f.modes[m][n];
  return poses_.pose(f.frame_body, frame).apply(s);
}

void SceneBuilder::add_segment(const Vec3& a, const Vec3& b, float radius, int mesh, const glm::vec4& color,
                               std::vector<DrawItem>& out) const {
  out.push_back({mesh, segment_transform(a, b, radius), color, true});
}

void SceneBuilder::build(int frame, FrameScene& out) const {
  out.clear();
  out.time = run_->time(frame);
  for (const Part& p : ground_parts_) out.items.push_back({p.mesh, p.local, p.color, p.cull});
  for (size_t b = 0; b < body_parts_.size(); ++b) {
    const Pose pose = poses_.pose(int(b), frame);
    const glm::mat4 body = to_glm(pose.r, pose.A);
    for (const Part& p : body_parts_[b]) out.items.push_back({p.mesh, body * p.local, p.color, p.cull});
  }
  for (const Spring& s : springs_) {
    const Vec3 a = poses_.pose(s.body1, frame).apply(s.p1), b = poses_.pose(s.body2, frame).apply(s.p2);
    if (s.line) {
      add_segment(a, b, s.radius, MeshLibrary::kCylinder, s.color, out.items);
    } else {
      // The coil is rebuilt at its current length (a scaled coil would flatten its wire).
      const double len = (b - a).norm();
      build_helix(meshes_->edit(s.mesh), s.radius, float(len), 0.12f * s.radius, s.turns);
      meshes_->touch(s.mesh);
      const Mat3 R = len > 1e-12 ? frame_from_axis((b - a) / len) : Mat3::Identity();
      out.items.push_back({s.mesh, to_glm(0.5 * (a + b), R), s.color, false});
      // End caps: small discs where the coil attaches.
      for (const Vec3& e : {a, b}) {
        const glm::mat4 m = glm::scale(to_glm(e, Mat3::Identity()), glm::vec3(float(s.radius * 0.25)));
        out.items.push_back({MeshLibrary::kSphere, m, kJoint, true});
      }
    }
  }
  for (size_t k = 0; k < run_->flexible.size(); ++k) {
    const FlexSpec& f = run_->flexible[k];
    const float r = float(f.radius > 0 ? f.radius : 0.008 * size_);
    const glm::vec4 c = to_color(f.color);
    for (const auto& [i, j] : f.elements) {
      const Vec3 a = flex_node(int(k), i, frame), b = flex_node(int(k), j, frame);
      add_segment(a, b, r, MeshLibrary::kCylinder, c, out.items);
    }
    for (size_t n = 0; n < f.nodes.size(); ++n) {
      const glm::mat4 m = glm::scale(to_glm(flex_node(int(k), int(n), frame), Mat3::Identity()), glm::vec3(r));
      out.items.push_back({MeshLibrary::kSphere, m, c, true});
    }
  }
  if (options_.show_joints) {
    for (const JointSpec& j : run_->joints) {
      const Pose p1 = poses_.pose(j.body1, frame);
      const Vec3 at = p1.apply(j.point1);
      const glm::mat4 m = glm::scale(to_glm(at, Mat3::Identity()), glm::vec3(float(marker_)));
      out.items.push_back({MeshLibrary::kSphere, m, kJoint, true});
      if (j.type == "revolute" || j.type == "cylindrical" || j.type == "screw" || j.type == "translational") {
        const Vec3 axis = (p1.A * j.axis1).normalized() * (4 * marker_);
        add_segment(at - axis, at + axis, float(0.35 * marker_), MeshLibrary::kCylinder, kJoint, out.items);
      }
    }
  }
  if (arrow_scale_ > 0) {
    const Table& o = *run_->outputs;
    const int row = std::min(frame, o.rows - 1);
    for (const Arrow& a : arrows_) {
      const Vec3 F(o.at(row, a.col), o.at(row, a.col + 1), o.at(row, a.col + 2));
      const double len = F.norm() * arrow_scale_;
      if (len < 1e-9 * size_) continue;
      const Vec3 base = poses_.pose(a.body2, frame).apply(a.p2);
      const Vec3 dir = F.normalized();
      const double head = std::min(0.3 * len, 0.04 * size_);
      const double shaft_r = 0.006 * size_;
      add_segment(base, base + dir * (len - head), float(shaft_r), MeshLibrary::kCylinder, kArrow, out.items);
      const glm::mat4 cone = to_glm(base + dir * (len - 0.5 * head), frame_from_axis(dir)) *
                             glm::scale(glm::mat4(1.0f), glm::vec3(float(2.2 * shaft_r), float(2.2 * shaft_r), float(head)));
      out.items.push_back({MeshLibrary::kCone, cone, kArrow, true});
    }
  }
  for (const Trail& t : trails_) out.trails.push_back({&t.points, std::min<int>(frame + 1, int(t.points.size())), t.color});
}

}  // namespace gimbal::render
