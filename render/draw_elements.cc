#include "render/draw_elements.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <glm/gtc/matrix_transform.hpp>

#include "common/math/euler_params.h"

namespace gimbal::render {

const glm::vec4 kArrowColor(0.85f, 0.22f, 0.12f, 1.0f);

namespace {

const glm::vec4 kNeutral(0.62f, 0.64f, 0.67f, 1.0f);     // bodies drawn as their equivalent box
const glm::vec4 kSpring(0.55f, 0.57f, 0.60f, 1.0f);
const glm::vec4 kString(0.15f, 0.15f, 0.17f, 1.0f);
const glm::vec4 kJoint(0.12f, 0.12f, 0.14f, 1.0f);

glm::vec4 to_color(const Rgba& c) { return glm::vec4(float(c[0]), float(c[1]), float(c[2]), float(c[3])); }
Vec3 to_vec(const glm::vec4& v) { return Vec3(v.x, v.y, v.z); }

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

std::vector<BodyPart> parts_of(const SceneContext& ctx, const std::vector<VisualSpec>& visuals, const glm::vec4& fallback) {
  std::vector<BodyPart> out;
  for (const auto& v : visuals) {
    BodyPart p;
    if (!visual_transform(v, *ctx.meshes, p.mesh, p.local)) continue;
    p.color = v.has_color ? to_color(v.color) : fallback;
    p.cull = ctx.meshes->mesh(p.mesh).closed && glm::determinant(glm::mat3(p.local)) > 0;
    ctx.meshes->mesh(p.mesh).bounds(p.lo, p.hi);
    out.push_back(p);
  }
  return out;
}

// Place a unit z-aligned primitive between points a and b with radius r.
glm::mat4 segment_transform(const Vec3& a, const Vec3& b, double r) {
  const Vec3 d = b - a;
  const double len = d.norm();
  const Mat3 R = len > 1e-12 ? frame_from_axis(d / len) : Mat3::Identity();
  return to_glm(0.5 * (a + b), R) * glm::scale(glm::mat4(1.0f), glm::vec3(float(r), float(r), float(len)));
}
void add_segment(const Vec3& a, const Vec3& b, double radius, const glm::vec4& color, std::vector<DrawItem>& out) {
  out.push_back({MeshLibrary::kCylinder, segment_transform(a, b, radius), color, true});
}
void add_ball(const Vec3& at, double radius, const glm::vec4& color, std::vector<DrawItem>& out) {
  out.push_back({MeshLibrary::kSphere, glm::scale(to_glm(at, Mat3::Identity()), glm::vec3(float(radius))), color, true});
}
// The 8 corners of a box of half size h about p (a sphere or a segment's end).
void cube_points(const Vec3& p, double h, const PointSink& sink) {
  for (int k = 0; k < 8; ++k) sink(p + h * Vec3((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1));
}

class Bodies final : public DrawElement {
 public:
  Bodies(const SceneContext& ctx, std::vector<std::vector<BodyPart>> parts, std::vector<BodyPart> ground)
      : ctx_(ctx), parts_(std::move(parts)), ground_(std::move(ground)) {}
  void build(int frame, FrameScene& out) const override {
    for (const BodyPart& p : ground_) out.items.push_back({p.mesh, p.local, p.color, p.cull});
    for (size_t b = 0; b < parts_.size(); ++b) {
      const Pose pose = ctx_.poses->pose(int(b), frame);
      const glm::mat4 body = to_glm(pose.r, pose.A);
      for (const BodyPart& p : parts_[b]) out.items.push_back({p.mesh, body * p.local, p.color, p.cull});
    }
  }
  void frame_points(int frame, const PointSink& sink) const override {
    for (const BodyPart& p : ground_)
      if (p.mesh != MeshLibrary::kPlane) part_corners(p, glm::mat4(1.0f), sink);
    for (size_t b = 0; b < parts_.size(); ++b) {
      const Pose pose = ctx_.poses->pose(int(b), frame);
      const glm::mat4 body = to_glm(pose.r, pose.A);
      for (const BodyPart& p : parts_[b])
        if (p.mesh != MeshLibrary::kPlane) part_corners(p, body, sink);
    }
  }

 private:
  const SceneContext& ctx_;
  std::vector<std::vector<BodyPart>> parts_;
  std::vector<BodyPart> ground_;
};

// Coils and lines between two body points, at their current length every frame.
class Links final : public DrawElement {
 public:
  explicit Links(const SceneContext& ctx) : ctx_(ctx) {
    const RunData& run = *ctx.run;
    for (const ForceSpec& f : run.forces) {
      if (f.draw == ForceDraw::kNone) continue;
      Link s{run.body_index(f.body1), run.body_index(f.body2), f.point1, f.point2, {}, f.draw == ForceDraw::kLine, {}, 0};
      s.color = f.color ? to_color(*f.color) : s.line ? kString : kSpring;
      const double l0 = (position(s, true, 0) - position(s, false, 0)).norm();
      if (s.line) s.coil.radius = float(f.radius > 0 ? f.radius : 0.003 * ctx.size);
      else s.coil = coil_shape(l0, ctx.size, f.radius, f.turns);
      s.mesh = s.line ? int(MeshLibrary::kCylinder) : ctx.meshes->add(make_helix());
      links_.push_back(s);
    }
    for (const JointSpec& j : run.joints)
      if (joint_marker_for_type(j.type) == JointMarker::kLine) {
        Link s{run.body_index(j.body1), run.body_index(j.body2), j.point1, j.point2, {}, true, kString, 0};
        s.coil.radius = float(0.003 * ctx.size);
        s.mesh = MeshLibrary::kCylinder;
        links_.push_back(s);
      }
  }
  void build(int frame, FrameScene& out) const override {
    for (const Link& s : links_) {
      const Vec3 a = position(s, true, frame), b = position(s, false, frame);
      if (s.line) {
        add_segment(a, b, s.coil.radius, s.color, out.items);
        continue;
      }
      // The coil is rebuilt at its current length (a scaled coil would flatten its wire).
      const double len = (b - a).norm();
      build_helix(ctx_.meshes->edit(s.mesh), s.coil.radius, float(len), s.coil.wire, s.coil.turns);
      ctx_.meshes->touch(s.mesh);
      const Mat3 R = len > 1e-12 ? frame_from_axis((b - a) / len) : Mat3::Identity();
      out.items.push_back({s.mesh, to_glm(0.5 * (a + b), R), s.color, false});
      for (const Vec3& e : {a, b}) add_ball(e, s.coil.radius * 0.25, kJoint, out.items);   // where it attaches
    }
  }
  void frame_points(int frame, const PointSink& sink) const override {
    for (const Link& s : links_) {
      const double r = s.coil.radius + s.coil.wire;
      cube_points(position(s, true, frame), r, sink);
      cube_points(position(s, false, frame), r, sink);
    }
  }

 private:
  struct Link { int body1, body2; Vec3 p1, p2; CoilShape coil; bool line; glm::vec4 color; int mesh; };
  Vec3 position(const Link& s, bool first, int frame) const {
    return first ? ctx_.poses->pose(s.body1, frame).apply(s.p1) : ctx_.poses->pose(s.body2, frame).apply(s.p2);
  }
  const SceneContext& ctx_;
  std::vector<Link> links_;
};

// A flexible body drawn from its nodes and elements, the deformation magnified by σ
// (SceneOptions::magnify) about the rigid motion that best fits it at the body's attachments
// (the nodes that joints and two-body force elements hold): u_n = Σ_m q_m Φ_mn, r_n = t + θ × (s̄_n − c)
// with t, θ the least-squares fit of u at the attached nodes (c their centroid; where the
// translations do not fix θ, at one attachment or about a line of collinear ones, the nodal
// rotation Ψa there), and the node drawn at s̄_n + r_n + σ (u_n − r_n). σ = 1 is the true shape;
// a single support (a clamp) keeps its place and slope at any σ, several keep their place up to
// the deformation between them; a body with no support is magnified about its frame (r = 0).
// docs/render.md, "Flexible bodies".
class Flexible final : public DrawElement {
 public:
  explicit Flexible(const SceneContext& ctx) : ctx_(ctx), attached_(ctx.run->flexible.size()) {
    const RunData& run = *ctx.run;
    for (size_t k = 0; k < run.flexible.size(); ++k) {
      const FlexSpec& f = run.flexible[k];
      const std::string& body = f.frame_body.empty() ? f.name : f.frame_body;
      const auto attach = [&](const std::string& b, const Vec3& p) {
        if (b != body) return;
        const int n = nearest_node(f, p);
        if (n >= 0 && std::find(attached_[k].begin(), attached_[k].end(), n) == attached_[k].end()) attached_[k].push_back(n);
      };
      for (const JointSpec& j : run.joints) {
        attach(j.body1, j.point1);
        attach(j.body2, j.point2);
      }
      for (const ForceSpec& fo : run.forces) {  // elements between two bodies; a load is not a support
        if (fo.body2.empty()) continue;
        attach(fo.body1, fo.point1);
        attach(fo.body2, fo.point2);
      }
    }
  }
  void build(int frame, FrameScene& out) const override {
    for (size_t k = 0; k < ctx_.run->flexible.size(); ++k) {
      const FlexSpec& f = ctx_.run->flexible[k];
      const double r = radius(f);
      const glm::vec4 c = to_color(f.color);
      shape(int(k), frame);
      for (const auto& [i, j] : f.elements) add_segment(drawn_[size_t(i)], drawn_[size_t(j)], r, c, out.items);
      for (size_t n = 0; n < f.nodes.size(); ++n) add_ball(drawn_[n], r, c, out.items);
    }
  }
  void frame_points(int frame, const PointSink& sink) const override {
    for (size_t k = 0; k < ctx_.run->flexible.size(); ++k) {
      shape(int(k), frame);
      for (size_t n = 0; n < ctx_.run->flexible[k].nodes.size(); ++n)
        cube_points(drawn_[n], radius(ctx_.run->flexible[k]), sink);
    }
  }

 private:
  double radius(const FlexSpec& f) const { return f.radius > 0 ? f.radius : 0.008 * ctx_.size; }
  // The node nearest p within 1 % of the body's size, or -1.
  static int nearest_node(const FlexSpec& f, const Vec3& p) {
    double size = 0, best = 1e300;
    int at = -1;
    for (const Vec3& s : f.nodes) size = std::max(size, s.norm());
    for (size_t n = 0; n < f.nodes.size(); ++n) {
      const double d = (f.nodes[n] - p).norm();
      if (d < best) best = d, at = int(n);
    }
    return best <= 0.01 * std::max(size, 1e-3) ? at : -1;
  }
  // drawn_[n]: node n of flexible body k at `frame`, global (the magnification above).
  void shape(int k, int frame) const {
    const FlexSpec& f = ctx_.run->flexible[size_t(k)];
    const double sigma = ctx_.options.magnify;
    u_.resize(f.nodes.size());
    drawn_.resize(f.nodes.size());
    for (size_t n = 0; n < f.nodes.size(); ++n) {
      u_[n].setZero();
      for (size_t m = 0; m < f.modes.size(); ++m) u_[n] += ctx_.poses->modal(k, int(m), frame) * f.modes[m][n];
    }
    const std::vector<int>& S = attached_[size_t(k)];
    Vec3 t = Vec3::Zero(), theta = Vec3::Zero(), c = Vec3::Zero();
    if (sigma != 1 && !S.empty()) {
      for (int n : S) c += f.nodes[size_t(n)], t += u_[size_t(n)];
      c /= double(S.size());
      t /= double(S.size());
      // (Σ d̃ᵀd̃) θ = Σ d × (u − t), d = s̄ − c: the normal equations of u − t ≈ θ × d
      Mat3 N = Mat3::Zero();
      Vec3 rhs = Vec3::Zero();
      for (int n : S) {
        const Vec3 d = f.nodes[size_t(n)] - c;
        N += d.squaredNorm() * Mat3::Identity() - d * d.transpose();
        rhs += d.cross(u_[size_t(n)] - t);
      }
      // The rotation the nodal rotations give (mean over the attachments), for the directions the
      // translations leave open: all three at one attachment, the line's at collinear ones.
      Vec3 psi = Vec3::Zero();
      if (f.rotations.size() == f.modes.size())
        for (int n : S)
          for (size_t m = 0; m < f.rotations.size(); ++m)
            psi += ctx_.poses->modal(k, int(m), frame) * f.rotations[m][size_t(n)] / double(S.size());
      const Eigen::SelfAdjointEigenSolver<Mat3> eig(N);
      const double floor = 1e-9 * std::max(eig.eigenvalues().maxCoeff(), 1e-300);
      for (int i = 0; i < 3; ++i) {  // the pseudo-inverse, and ψ where it is singular
        const Vec3 e = eig.eigenvectors().col(i);
        const double l = eig.eigenvalues()[i];
        theta += e * (l > floor ? e.dot(rhs) / l : e.dot(psi));
      }
    }
    const Pose pose = ctx_.poses->pose(f.frame_body, frame);
    for (size_t n = 0; n < f.nodes.size(); ++n) {
      const Vec3 rigid = t + theta.cross(f.nodes[n] - c);
      drawn_[n] = pose.apply(f.nodes[n] + rigid + sigma * (u_[n] - rigid));
    }
  }
  const SceneContext& ctx_;
  std::vector<std::vector<int>> attached_;  // per flexible body: its attached nodes
  mutable std::vector<Vec3> u_, drawn_;     // scratch, sized once per body
};

class JointMarkers final : public DrawElement {
 public:
  explicit JointMarkers(const SceneContext& ctx) : ctx_(ctx), marker_(0.012 * ctx.size) {}
  void build(int frame, FrameScene& out) const override {
    for (const JointSpec& j : ctx_.run->joints) {
      const Pose p1 = ctx_.poses->pose(j.body1, frame);
      const Vec3 at = p1.apply(j.point1);
      add_ball(at, marker_, kJoint, out.items);
      if (joint_marker_for_type(j.type) == JointMarker::kAxis) {
        const Vec3 axis = (p1.A * j.axis1).normalized() * (4 * marker_);
        add_segment(at - axis, at + axis, 0.35 * marker_, kJoint, out.items);
      }
    }
  }
  void frame_points(int frame, const PointSink& sink) const override {
    for (const JointSpec& j : ctx_.run->joints) cube_points(ctx_.poses->pose(j.body1, frame).apply(j.point1), 4 * marker_, sink);
  }

 private:
  const SceneContext& ctx_;
  double marker_;
};

class Arrows final : public DrawElement {
 public:
  Arrows(const SceneContext& ctx, double scale) : ctx_(ctx), scale_(scale) {
    const RunData& run = *ctx.run;
    for (const JointSpec& j : run.joints) {
      const int c = run.outputs ? run.outputs->find(j.name + ".fx") : -1;
      if (c < 0 || run.outputs->find(j.name + ".fy") != c + 1 || run.outputs->find(j.name + ".fz") != c + 2) continue;
      arrows_.push_back({run.body_index(j.body2), j.point2, c});
    }
  }
  void build(int frame, FrameScene& out) const override {
    for (const Arrow& a : arrows_) {
      Vec3 base, tip;
      if (!ends(a, frame, base, tip)) continue;
      const double len = (tip - base).norm(), head = std::min(0.3 * len, 0.06 * ctx_.size);
      const double shaft_r = 0.009 * ctx_.size;
      const Vec3 dir = (tip - base) / len;
      add_segment(base, base + dir * (len - head), shaft_r, kArrowColor, out.items);
      const glm::mat4 cone = to_glm(base + dir * (len - 0.5 * head), frame_from_axis(dir)) *
                             glm::scale(glm::mat4(1.0f), glm::vec3(float(2.4 * shaft_r), float(2.4 * shaft_r), float(head)));
      out.items.push_back({MeshLibrary::kCone, cone, kArrowColor, true});
    }
  }
  void frame_points(int frame, const PointSink& sink) const override {
    for (const Arrow& a : arrows_) {
      Vec3 base, tip;
      if (!ends(a, frame, base, tip)) continue;
      cube_points(base, 0.022 * ctx_.size, sink);
      cube_points(tip, 0.022 * ctx_.size, sink);
    }
  }

 private:
  struct Arrow { int body2; Vec3 p2; int col; };   // col: index of <joint>.fx in outputs
  bool ends(const Arrow& a, int frame, Vec3& base, Vec3& tip) const {
    const Table& o = *ctx_.run->outputs;
    const int row = std::min(frame, o.rows - 1);
    if (row < 0) return false;
    const Vec3 F(o.at(row, a.col), o.at(row, a.col + 1), o.at(row, a.col + 2));
    if (F.norm() * scale_ < 1e-9 * ctx_.size) return false;
    base = ctx_.poses->pose(a.body2, frame).apply(a.p2);
    tip = base + F * scale_;
    return true;
  }
  const SceneContext& ctx_;
  double scale_;
  std::vector<Arrow> arrows_;
};

class Trails final : public DrawElement {
 public:
  explicit Trails(const SceneContext& ctx) {
    for (const TrailSpec& t : ctx.run->trails) {
      Path path;
      path.color = to_color(t.color);
      for (int f = 0; f < ctx.run->frames(); ++f) {
        const Vec3 p = ctx.poses->pose(t.body, f).apply(t.point);
        path.points.emplace_back(float(p.x()), float(p.y()), float(p.z()));
      }
      paths_.push_back(std::move(path));
    }
  }
  void build(int frame, FrameScene& out) const override {
    for (const Path& t : paths_) out.trails.push_back({&t.points, std::min<int>(frame + 1, int(t.points.size())), t.color});
  }
  void frame_points(int frame, const PointSink& sink) const override {
    if (frame != 0) return;   // the whole path is drawn by the last frame: its points once
    for (const Path& t : paths_)
      for (const glm::vec3& p : t.points) sink(Vec3(p.x, p.y, p.z));
  }

 private:
  struct Path { std::vector<glm::vec3> points; glm::vec4 color; };
  std::vector<Path> paths_;
};

}  // namespace

void part_corners(const BodyPart& part, const glm::mat4& body, const PointSink& sink) {
  const glm::vec3 &lo = part.lo, &hi = part.hi;
  const glm::mat4 m = body * part.local;
  for (int k = 0; k < 8; ++k)
    sink(to_vec(m * glm::vec4((k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z, 1.0f)));
}

std::vector<std::vector<BodyPart>> body_parts(const SceneContext& ctx) {
  std::vector<std::vector<BodyPart>> out;
  for (size_t b = 0; b < ctx.run->bodies.size(); ++b) {
    const BodySpec& body = ctx.run->bodies[b];
    std::vector<BodyPart> parts = parts_of(ctx, body.visuals, palette_color(int(b)));
    if (body.visuals.empty()) {
      const Vec3 box = body.equivalent_box.minCoeff() > 0 ? body.equivalent_box : Vec3::Constant(0.1);
      parts.push_back({MeshLibrary::kBox,
                       glm::scale(glm::mat4(1.0f), glm::vec3(float(box.x()), float(box.y()), float(box.z()))),
                       kNeutral, true});
    }
    out.push_back(std::move(parts));
  }
  return out;
}

std::vector<BodyPart> ground_parts(const SceneContext& ctx) { return parts_of(ctx, ctx.run->ground_visuals, kNeutral); }

std::unique_ptr<DrawElement> make_bodies(const SceneContext& ctx, std::vector<std::vector<BodyPart>> parts,
                                         std::vector<BodyPart> ground) {
  return std::make_unique<Bodies>(ctx, std::move(parts), std::move(ground));
}
std::unique_ptr<DrawElement> make_links(const SceneContext& ctx) { return std::make_unique<Links>(ctx); }
std::unique_ptr<DrawElement> make_flexible(const SceneContext& ctx) { return std::make_unique<Flexible>(ctx); }
std::unique_ptr<DrawElement> make_joint_markers(const SceneContext& ctx) { return std::make_unique<JointMarkers>(ctx); }
std::unique_ptr<DrawElement> make_arrows(const SceneContext& ctx, double scale) {
  return std::make_unique<Arrows>(ctx, scale);
}
std::unique_ptr<DrawElement> make_trails(const SceneContext& ctx) { return std::make_unique<Trails>(ctx); }

double largest_reaction(const RunData& run) {
  double fmax = 0;
  if (!run.outputs) return 0;
  for (const JointSpec& j : run.joints) {
    const int c = run.outputs->find(j.name + ".fx");
    if (c < 0 || run.outputs->find(j.name + ".fy") != c + 1 || run.outputs->find(j.name + ".fz") != c + 2) continue;
    for (int r = 0; r < run.outputs->rows; ++r)
      fmax = std::max(fmax, Vec3(run.outputs->at(r, c), run.outputs->at(r, c + 1), run.outputs->at(r, c + 2)).norm());
  }
  return fmax;
}

CoilShape coil_shape(double l0, double size, double radius, double turns) {
  CoilShape c;
  l0 = std::max(l0, 1e-3 * size);
  // A coil about a twelfth of its length wide, within 0.6 % .. 3 % of the scene; about one turn per
  // 2.2 coil radii of length, so a long spring keeps the look of a coil.
  c.radius = float(radius > 0 ? radius : std::clamp(l0 / 12, 0.006 * size, 0.03 * size));
  c.turns = float(turns > 0 ? turns : std::clamp(std::round(l0 / (2.2 * c.radius)), 5.0, 60.0));
  c.wire = std::max(0.12f * c.radius, float(5e-4 * size));
  return c;
}

}  // namespace gimbal::render
