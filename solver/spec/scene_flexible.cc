// The `flexible_bodies:` list (docs/scene_format.md, docs/flexible.md): a built-in beam
// finite-element model reduced to its lowest modes, or the modes of a modal file. A flexible body
// is a Body of the model like any other (joints, forces, points and measures name it); its reduced
// model is built once every joint has been read, so that Craig–Bampton can take the joints'
// nodes as its boundary.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "common/errors.h"
#include "common/limits.h"
#include "common/math/euler_params.h"
#include "solver/flex/beam_model.h"
#include "solver/flex/modal_body.h"
#include "solver/flex/modal_file.h"
#include "solver/kinematics/marker.h"
#include "solver/model/attachment.h"
#include "solver/spec/scene_loader.h"
#include "solver/spec/scene_parts.h"

namespace gimbal::spec {

namespace {

namespace fs = std::filesystem;

// A polyline [[x, y, z], ...] (global, t = 0).
std::optional<std::vector<Vec3>> read_polyline(SceneReader& r, const YAML::Node& n, const std::string& what) {
  if (!n.IsSequence() || n.size() < 2) {
    r.error(n, what + ": expected a polyline of at least two points [[x, y, z], ...]");
    return std::nullopt;
  }
  std::vector<Vec3> pts;
  for (size_t k = 0; k < n.size(); ++k) {
    const auto v = r.vec3(n[k], what + " point " + std::to_string(k + 1));
    if (!v) return std::nullopt;
    pts.push_back(*v);
  }
  return pts;
}

// elements: a whole number for every segment, or one per segment.
std::vector<int> read_element_counts(SceneReader& r, const YAML::Node& n, const std::string& what) {
  std::vector<int> counts;
  auto one = [&](const YAML::Node& v) {
    const auto x = r.number(v, what);
    if (!x) return;
    if (*x < 1 || *x != std::floor(*x) || *x > 10000) r.error(v, what + ": a whole number of elements >= 1 per segment");
    else counts.push_back(static_cast<int>(*x));
  };
  if (n.IsSequence()) {
    for (size_t k = 0; k < n.size(); ++k) one(n[k]);
  } else {
    one(n);
  }
  return counts;
}

void read_section(SceneReader& r, const YAML::Node& n, const std::string& what, flex::SectionSpec* s) {
  if (!r.check_map(n, what, {"area", "Iy", "Iz", "J", "Ip", "box", "tube", "rectangle", "circle", "up",
                             "shear_factor_y", "shear_factor_z"}))
    return;
  s->loc = r.loc(n);
  const auto num = [&](const char* key, double* out) {
    if (n[key]) *out = r.number(n[key], what + " " + key).value_or(0);
  };
  int shapes = 0;
  if (n["box"]) {
    ++shapes;
    s->shape = flex::SectionShape::kBox;
    if (const auto v = r.numbers(n["box"], what + " box [width, height, wall]", 3, 3)) {
      s->width = (*v)[0];
      s->height = (*v)[1];
      s->wall = (*v)[2];
    }
  }
  if (n["tube"]) {
    ++shapes;
    s->shape = flex::SectionShape::kTube;
    if (const auto v = r.numbers(n["tube"], what + " tube [diameter, wall]", 2, 2)) {
      s->diameter = (*v)[0];
      s->wall = (*v)[1];
    }
  }
  if (n["rectangle"]) {
    ++shapes;
    s->shape = flex::SectionShape::kRectangle;
    if (const auto v = r.numbers(n["rectangle"], what + " rectangle [width, height]", 2, 2)) {
      s->width = (*v)[0];
      s->height = (*v)[1];
    }
  }
  if (n["circle"]) {
    ++shapes;
    s->shape = flex::SectionShape::kCircle;
    num("circle", &s->diameter);
  }
  const bool general = n["area"] || n["Iy"] || n["Iz"] || n["J"];
  if (shapes > 1 || (shapes == 1 && general))
    r.error(n, what + ": give one of {area, Iy, Iz, J}, box, tube, rectangle or circle");
  if (shapes == 0) {
    s->shape = flex::SectionShape::kGeneral;
    for (const char* key : {"area", "Iy", "Iz", "J"})
      if (!n[key]) r.error(n, what + ": missing required key '" + key + "' (or give box, tube, rectangle or circle)");
    num("area", &s->area);
    num("Iy", &s->Iy);
    num("Iz", &s->Iz);
    num("J", &s->J);
  }
  num("Ip", &s->Ip);
  num("shear_factor_y", &s->shear_factor_y);
  num("shear_factor_z", &s->shear_factor_z);
  if (n["up"]) s->up_local = r.vec3(n["up"], what + " up").value_or(s->up_local);
}

void read_material(SceneReader& r, const YAML::Node& n, const std::string& what, flex::MaterialSpec* m) {
  if (!r.check_map(n, what, {"E", "G", "density"})) return;
  m->loc = r.loc(n);
  for (const char* key : {"E", "G", "density"}) {
    if (!r.require(n, key, what)) continue;
    const double v = r.number(n[key], what + " " + key).value_or(0);
    if (std::string(key) == "E") m->E = v;
    else if (std::string(key) == "G") m->G = v;
    else m->density = v;
  }
}

// The node of `nodes` nearest to s̄ (the first of equals).
int nearest_node(const std::vector<Vec3>& nodes, const Vec3& s) {
  int best = 0;
  for (size_t k = 1; k < nodes.size(); ++k)
    if ((nodes[k] - s).norm() < (nodes[static_cast<size_t>(best)] - s).norm()) best = static_cast<int>(k);
  return best;
}

// The point where joint j attaches to body b (null when it does not).
const Vec3* joint_point_on(const Joint& j, int b) {
  return j.body_i == b ? &j.frame_i.s_local : j.body_j == b ? &j.frame_j.s_local : nullptr;
}

}  // namespace

// visual: {color: ..., radius: m}: the tube drawn along the deformed centreline.
void Loader::read_flexible_visual(const YAML::Node& n, const std::string& what, FlexibleVisual* v) {
  if (!r_.check_map(n, what, {"color", "radius"})) return;
  if (n["radius"]) {
    const auto x = r_.number(n["radius"], what + " radius");
    if (x && *x <= 0) r_.error(n["radius"], what + ": radius must be > 0 (m)");
    else if (x) v->radius = *x;
  }
  if (n["color"]) {
    if (const auto c = read_color(r_, n["color"], what + " color")) v->color = *c;
  }
}

// Reports every line "file:line:col: error: message" of a solver/flex InputError at its own place.
// A solver/flex error: each located message at its own place (a modal file's line, the scene's
// key), an unlocated one at the scene entity that caused it.
void Loader::report(const InputError& e, const SourceLoc& fallback) {
  if (e.located.empty()) {
    r_.error(fallback, e.what());
    return;
  }
  for (const auto& m : e.located) r_.error(m.where, m.message);
}

void Loader::read_flexible_body(const YAML::Node& n) {
  const std::string name = element_name(n, "flexible body", m_.bodies.size(), body_names_);
  const std::string what = quoted("flexible body", name);
  Body b;
  b.name = name;
  b.loc = r_.loc(n);
  PendingFlexible pending;
  pending.body = static_cast<int>(m_.bodies.size());
  auto done = [&] {
    m_.bodies.push_back(b);
    body_names_.push_back(name);
    pending_flexible_.push_back(pending);
  };
  if (!r_.check_map(n, what, {"name", "beam", "modal_file", "modes", "craig_bampton", "boundary",
                              "static_correction", "damping_ratio", "geometric_stiffening", "points", "visual",
                              "position", "orientation", "velocity", "angular_velocity"})) {
    pending.ok = false;
    done();
    return;
  }
  if (name == "ground") r_.error(n["name"], "flexible body 'ground': the name is reserved for the inertial frame");
  read_modal_options(n, what, &b, &pending);
  read_flexible_shape(n, what, &b, &pending);
  read_flexible_points(n, what, &b, &pending);
  done();
}

// modes, craig_bampton, static_correction, geometric_stiffening, damping_ratio, boundary (nodes:
// read after the shape), the initial rates and the visual.
void Loader::read_modal_options(const YAML::Node& n, const std::string& what, Body* body, PendingFlexible* pend) {
  Body& b = *body;
  PendingFlexible& pending = *pend;
  flex::ModalOptions& opts = pending.options;
  opts.loc = r_.loc(n);
  if (n["modes"]) {
    const auto v = r_.number(n["modes"], what + " modes");
    if (v && (*v < 0 || *v != std::floor(*v) || *v > kMaxModes))
      r_.error(n["modes"], what + ": modes must be a whole number in 0.." + std::to_string(kMaxModes));
    else if (v) opts.modes = static_cast<int>(*v);
    opts.loc = r_.loc(n["modes"]);
  }
  if (n["craig_bampton"]) opts.craig_bampton = r_.boolean(n["craig_bampton"], what + " craig_bampton").value_or(false);
  if (n["static_correction"])
    opts.static_correction = r_.boolean(n["static_correction"], what + " static_correction").value_or(false);
  if (n["geometric_stiffening"]) {
    opts.geometric_stiffening = r_.boolean(n["geometric_stiffening"], what + " geometric_stiffening").value_or(false);
    b.flexible_geometric_stiffening = opts.geometric_stiffening;
  }
  if (n["damping_ratio"]) {
    const YAML::Node d = n["damping_ratio"];
    if (d.IsSequence()) opts.damping_ratio = r_.numbers(d, what + " damping_ratio", 1, 10000).value_or(std::vector<double>{});
    else if (const auto v = r_.number(d, what + " damping_ratio")) opts.damping_ratio = {*v};
    for (double z : opts.damping_ratio)
      if (z < 0 || z >= 1) r_.error(d, what + ": damping_ratio must be in [0, 1)");
  }
  if (n["velocity"]) b.v0 = r_.vec3(n["velocity"], what + " velocity").value_or(Vec3::Zero());
  if (n["angular_velocity"]) b.w0 = r_.vec3(n["angular_velocity"], what + " angular_velocity").value_or(Vec3::Zero());
  if (n["visual"]) pending.visual = n["visual"];

}

// beam (the frame at the undeformed centre of mass, global axes at t = 0) or modal_file (the
// frame where position/orientation put it); the nodes in the frame.
void Loader::read_flexible_shape(const YAML::Node& n, const std::string& what, Body* body, PendingFlexible* pend) {
  Body& b = *body;
  PendingFlexible& pending = *pend;
  if (n["beam"] && n["modal_file"]) r_.error(n["modal_file"], what + ": give either beam or modal_file, not both");
  if (!n["beam"] && !n["modal_file"]) r_.error(n, what + ": missing required key 'beam' (or 'modal_file')");
  if (n["beam"]) {
    if (n["position"] || n["orientation"])
      r_.error(n["position"] ? n["position"] : n["orientation"],
               what + ": a beam body's frame is its undeformed centre of mass, with global axes at t = 0 (give the "
                      "nodes where they are)");
    if (!read_beam(n["beam"], what + " beam", &pending.beam)) pending.ok = false;
    // Its frame: origin at the undeformed centre of mass, axes global at t = 0.
    if (pending.ok) {
      try {
        const flex::BeamModel model = flex::assemble_beam(pending.beam);
        Vec3 cm = Vec3::Zero();
        for (const auto& mp : model.mass_points) cm += mp.mass * mp.s_local;
        cm /= model.total_mass();
        b.r0 = cm;
        for (auto& poly : pending.beam.polylines)
          for (Vec3& p : poly.points_local) p -= cm;
        for (const Vec3& s : model.nodes_local) pending.nodes_local.push_back(s - cm);
        b.mass = model.total_mass();
      } catch (const InputError& e) {
        report(e, r_.loc(n["beam"]));
        pending.ok = false;
      }
    }
  } else if (n["modal_file"]) {
    if (const auto f = r_.string(n["modal_file"], what + " modal_file")) {
      const fs::path p = fs::path(*f).is_absolute() ? fs::path(*f) : fs::path(m_.scene_dir) / *f;
      pending.modal_file = p.string();
      pending.file_loc = r_.loc(n["modal_file"]);
    }
    if (n["position"]) b.r0 = r_.vec3(n["position"], what + " position").value_or(Vec3::Zero());
    if (n["orientation"]) b.p0 = read_orientation(r_, n["orientation"], what + " orientation").value_or(b.p0);
    if (!pending.modal_file.empty()) {
      try {
        flex::ModalOptions first = pending.options;
        first.craig_bampton = false;
        first.static_correction = false;
        const flex::ModalBody modal = flex::read_modal_file(pending.modal_file, first);
        pending.nodes_local = modal.nodes_local;
        b.mass = modal.inertia.mass;
      } catch (const InputError& e) {
        report(e, pending.file_loc);
        pending.ok = false;
      }
    }
  }
}

// points: {name: {node: k}} or {name: {at: [x, y, z]}} (global, t = 0; checked to lie on the body
// once its model is built), and the Craig-Bampton boundary nodes.
void Loader::read_flexible_points(const YAML::Node& n, const std::string& what, Body* body, PendingFlexible* pend) {
  Body& b = *body;
  PendingFlexible& pending = *pend;
  if (const YAML::Node pts = n["points"]) {
    if (!pts.IsMap()) {
      r_.error(pts, what + ": points: expected a map of name: {node: k} or {at: [x, y, z]}");
    } else {
      for (auto it = pts.begin(); it != pts.end(); ++it) {
        const std::string pn = it->first.Scalar();
        const std::string pw = what + " point '" + pn + "'";
        const YAML::Node v = it->second;
        if (!r_.check_map(v, pw, {"node", "at"})) continue;
        if (v["node"] && v["at"]) {
          r_.error(v, pw + ": give node or at, not both");
        } else if (v["node"]) {
          const auto k = r_.number(v["node"], pw + " node");
          const int count = static_cast<int>(pending.nodes_local.size());
          if (k && (*k < 0 || *k != std::floor(*k) || (pending.ok && *k >= count)))
            r_.error(v["node"], pw + ": node " + num(*k) + " does not exist (the body has nodes 0.." +
                                    std::to_string(count - 1) + ")");
          else if (k && pending.ok) b.points_local.emplace_back(pn, pending.nodes_local[static_cast<size_t>(*k)]);
        } else if (v["at"]) {
          if (const auto at = r_.vec3(v["at"], pw + " at")) {
            const Vec3 s = rotation_matrix(b.p0).transpose() * (*at - b.r0);
            b.points_local.emplace_back(pn, s);
            pending.point_checks.push_back({s, r_.loc(v["at"]), pw});
          }
        } else {
          r_.error(v, pw + ": give {node: k} or {at: [x, y, z]}");
        }
      }
    }
  }
  if (n["boundary"]) {
    const YAML::Node bn = n["boundary"];
    if (const auto v = r_.numbers(bn, what + " boundary (node numbers)", 1, 10000)) {
      for (double k : *v) {
        if (k < 0 || k != std::floor(k) || k >= static_cast<double>(pending.nodes_local.size()))
          r_.error(bn, what + ": boundary node " + num(k) + " does not exist");
        else pending.options.boundary_nodes.push_back(static_cast<int>(k));
      }
    }
    pending.boundary_given = true;
  }
}

bool Loader::read_beam(const YAML::Node& n, const std::string& what, flex::BeamSpec* spec) {
  if (!r_.check_map(n, what, {"nodes", "elements", "section", "material", "timoshenko", "rotary_inertia"})) return false;
  spec->loc = r_.loc(n);
  bool ok = r_.require(n, "nodes", what) & r_.require(n, "section", what) & r_.require(n, "material", what);
  if (!ok) return false;
  const YAML::Node nodes = n["nodes"];
  // One polyline [[x,y,z], ...] or a list of them (a frame: rails and cross members).
  const bool many = nodes.IsSequence() && nodes.size() > 0 && nodes[0].IsSequence() && nodes[0].size() > 0 &&
                    nodes[0][0].IsSequence();
  std::vector<YAML::Node> lines;
  if (many) for (size_t k = 0; k < nodes.size(); ++k) lines.push_back(nodes[k]);
  else lines.push_back(nodes);
  std::vector<std::vector<int>> counts;
  const YAML::Node el = n["elements"];
  for (size_t k = 0; k < lines.size(); ++k) {
    const auto pts = read_polyline(r_, lines[k], what + " nodes" + (many ? " (polyline " + std::to_string(k + 1) + ")" : ""));
    if (!pts) return false;
    flex::BeamPolyline poly;
    poly.points_local = *pts;
    poly.loc = r_.loc(lines[k]);
    // elements: one number for all; for a frame also a list with one entry (number or list) per polyline
    if (!el) poly.elements = {1};
    else if (many && el.IsSequence() && el.size() == lines.size()) poly.elements = read_element_counts(r_, el[k], what + " elements");
    else poly.elements = read_element_counts(r_, el, what + " elements");
    spec->polylines.push_back(poly);
  }
  // The elements over all polylines (one count for every segment, or one per segment): a dense
  // eigenproblem of their nodes' DOFs is solved at load (common/limits.h).
  long total = 0;
  for (const auto& poly : spec->polylines) {
    const long segments = static_cast<long>(poly.points_local.size()) - 1;
    if (poly.elements.size() == 1) total += segments * poly.elements[0];
    else for (int e : poly.elements) total += e;
  }
  if (total > limits::kMaxBeamElements) {
    r_.error(el ? el : n, what + ": " + std::to_string(total) + " elements; a flexible body has at most " +
                              std::to_string(limits::kMaxBeamElements) + " (docs/scene_format.md, \"Limits\")");
    return false;
  }
  read_section(r_, n["section"], what + " section", &spec->section);
  read_material(r_, n["material"], what + " material", &spec->material);
  if (n["timoshenko"]) spec->timoshenko = r_.boolean(n["timoshenko"], what + " timoshenko").value_or(false);
  if (n["rotary_inertia"]) spec->rotary_inertia = r_.boolean(n["rotary_inertia"], what + " rotary_inertia").value_or(false);
  return !r_.has_errors();
}

// After every joint: each flexible body's reduced model (Craig–Bampton's default boundary is the
// nodes its joints attach to), its mass and inertia, and every point attached to it checked.
void Loader::finish_flexible_bodies() {
  for (PendingFlexible& p : pending_flexible_) {
    Body& b = m_.bodies[static_cast<size_t>(p.body)];
    if (!p.ok || r_.has_errors()) continue;
    flex::ModalOptions opts = p.options;
    if (opts.craig_bampton && !p.boundary_given) {
      for (const Joint& j : m_.joints) {
        const Vec3* s = joint_point_on(j, p.body);
        if (!s) continue;
        const int k = nearest_node(p.nodes_local, *s);
        if ((p.nodes_local[static_cast<size_t>(k)] - *s).norm() < 1e-6 * std::max(1.0, s->norm()) &&
            std::find(opts.boundary_nodes.begin(), opts.boundary_nodes.end(), k) == opts.boundary_nodes.end())
          opts.boundary_nodes.push_back(k);
      }
      if (opts.boundary_nodes.empty())
        r_.error(opts.loc, quoted("flexible body", b.name) + ": craig_bampton needs boundary nodes: no joint attaches to a node "
                                                         "(give boundary: [k, ...])");
    }
    // Geometric stiffening: the unit cases' static solutions are held at the node of the body's
    // first joint (a blade at its hub, a pendulum at its pin; docs/flexible.md §4).
    if (opts.geometric_stiffening && opts.stiffening_held_node < 0) {
      for (const Joint& j : m_.joints) {
        if (const Vec3* s = joint_point_on(j, p.body)) {
          opts.stiffening_held_node = nearest_node(p.nodes_local, *s);
          break;
        }
      }
    }
    try {
      auto body = std::make_shared<flex::ModalBody>(
          p.modal_file.empty() ? flex::build_modal_body(p.beam, opts) : flex::read_modal_file(p.modal_file, opts));
      if (body->num_modes() > kMaxModes)
        r_.error(opts.loc, quoted("flexible body", b.name) + ": " + std::to_string(body->num_modes()) +
                               " modal coordinates; at most " + std::to_string(kMaxModes));
      b.mass = body->inertia.mass;
      b.J_local = body->inertia.J0;
      b.flexible = body;
    } catch (const InputError& e) {
      report(e, opts.loc);
      continue;
    }
    for (const auto& c : p.point_checks) {
      try {
        attachment_modes(b, c.s_local, Mat3::Identity(), c.loc);
      } catch (const InputError& e) {
        report(e, c.loc);
      }
    }
    if (p.visual && !p.visual.IsNull()) read_flexible_visual(p.visual, quoted("flexible body", b.name) + " visual", &b.flexible_visual);
  }
  // Joints and forces on flexible bodies attach at nodes or on the beam.
  for (const Joint& j : m_.joints)
    for (int side = 0; side < 2; ++side) {
      const int bi = side == 0 ? j.body_i : j.body_j;
      if (bi < 0 || !m_.bodies[static_cast<size_t>(bi)].flexible) continue;
      const JointFrame& f = side == 0 ? j.frame_i : j.frame_j;
      try {
        attachment_modes(m_.bodies[static_cast<size_t>(bi)], f.s_local, f.C_local, j.loc);
      } catch (const InputError& e) {
        report(e, j.loc);
      }
    }
  for (const auto& c : flexible_points_) {
    const Body& b = m_.bodies[static_cast<size_t>(c.body)];
    if (!b.flexible) continue;
    try {
      attachment_modes(b, c.s_local, Mat3::Identity(), c.loc);
    } catch (const InputError& e) {
      report(e, c.loc);
    }
  }
}

}  // namespace gimbal::spec
