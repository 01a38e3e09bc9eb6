#include "solver/io/model_json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include <Eigen/Eigenvalues>

#include "common/errors.h"
#include "common/mesh_file.h"
#include "common/render_settings.h"
#include "common/run_format.h"
#include "solver/forces/force_kinds.h"
#include "solver/io/road_json.h"

namespace gimbal {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }
json vec4(const Eigen::Vector4d& v) { return json::array({v[0], v[1], v[2], v[3]}); }

// Absolute mesh path -> "meshes/<name>", unique: a second file with the same base name gets
// "<stem>-2<ext>", and so on. A mesh that needs other files (OBJ materials, glTF buffers and
// textures) gets a folder of its own, "meshes/<stem>/<name>", with those files at their paths
// relative to it. The order is that of first use (ground visuals, then bodies).
std::vector<std::pair<std::string, std::string>> mesh_run_names(const Model& m) {
  std::vector<std::pair<std::string, std::string>> out;
  std::set<std::string> used;
  const auto add = [&](const std::vector<Visual>& vs) {
    for (const auto& v : vs) {
      if (v.shape != "mesh" || v.mesh_file.empty()) continue;
      bool seen = false;
      for (const auto& o : out) seen = seen || o.first == v.mesh_file;
      if (seen) continue;
      const fs::path p(v.mesh_file);
      std::string problem;
      const bool own_folder = !mesh_dependencies(p, &problem).empty();
      auto run_name = [&](int k) {
        const std::string stem = p.stem().string() + (k > 1 ? "-" + std::to_string(k) : "");
        return own_folder ? stem + "/" + p.filename().string() : stem + p.extension().string();
      };
      std::string name = run_name(1);
      for (int k = 2; used.count(name); ++k) name = run_name(k);
      used.insert(name);
      out.emplace_back(v.mesh_file, "meshes/" + name);
    }
  };
  add(m.ground_visuals);
  for (const auto& b : m.bodies) add(b.visuals);
  return out;
}

json visuals_json(const std::vector<Visual>& vs, const std::vector<std::pair<std::string, std::string>>& meshes) {
  json out = json::array();
  for (const auto& v : vs) {
    json j = json::object();
    j["shape"] = v.shape;
    if (v.shape == "box" || v.shape == "ellipsoid") j["size"] = vec(v.size);
    if (v.shape == "plane") j["size"] = json::array({v.size.x(), v.size.y()});
    if (v.shape == "sphere") j["radius"] = v.radius;
    if (v.shape == "cylinder" || v.shape == "capsule" || v.shape == "cone" || v.shape == "helix") {
      j["radius"] = v.radius;
      j["length"] = v.length;
    }
    if (v.shape == "mesh") {
      std::string file = v.mesh_file;
      for (const auto& m : meshes)
        if (m.first == v.mesh_file) file = m.second;
      j["file"] = file;
      j["scale"] = vec(v.scale);
    }
    j["position"] = vec(v.position_local);
    j["orientation"] = vec4(v.orientation_local);
    if (v.has_color) j["color"] = vec4(v.color);   // else the renderer's palette colour of the body
    out.push_back(j);
  }
  return out;
}

// "#rrggbb" of an RGB colour in 0..1 (the force `visual` contract with the renderer).
std::string color_hex(const Eigen::Vector4d& c) {
  char buf[8];
  const auto byte = [](double x) { return static_cast<int>(std::lround(std::clamp(x, 0.0, 1.0) * 255.0)); };
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c[0]), byte(c[1]), byte(c[2]));
  return buf;
}

std::string body_name(const Model& m, int b) {
  return b >= 0 ? m.bodies[static_cast<size_t>(b)].name : std::string("ground");
}

// A flexible body for the renderer (docs/run_directory.md): nodes in its frame, elements as node
// pairs, per mode the nodal translations Φ_k and small rotations Ψ_k, a drawing radius and colour.
json flexible_json(const Body& b) {
  const flex::ModalBody& f = *b.flexible;
  json j = {{"name", b.name}, {"body", b.name}, {"source", f.source}};
  j["nodes"] = json::array();
  for (const Vec3& s : f.nodes_local) j["nodes"].push_back(vec(s));
  j["elements"] = json::array();
  for (const auto& e : f.geometry.elements) j["elements"].push_back(json::array({e[0], e[1]}));
  j["modes"] = json::array();
  j["rotations"] = json::array();
  for (int i = 0; i < f.num_modes(); ++i) {
    json shape = json::array(), turn = json::array();
    for (int k = 0; k < f.num_nodes(); ++k) {
      shape.push_back(vec(f.Phi_node(k).col(i)));
      turn.push_back(vec(f.Psi_node(k).col(i)));
    }
    j["modes"].push_back(shape);
    j["rotations"].push_back(turn);
  }
  j["frequencies_hz"] = json::array();
  const VecX hz = f.frequencies_hz();
  for (int i = 0; i < f.num_modes(); ++i) j["frequencies_hz"].push_back(hz[i]);
  // The tube drawn: the given radius, else half the section's larger side.
  const flex::SectionSpec& s = f.geometry.section;
  double radius = b.flexible_visual.radius;
  if (radius <= 0) {
    if (s.width > 0 || s.height > 0) radius = 0.5 * std::max(s.width, s.height);
    else if (s.diameter > 0) radius = 0.5 * s.diameter;
    else if (s.area > 0) radius = std::sqrt(s.area / M_PI);
  }
  if (radius > 0) j["radius"] = radius;
  j["color"] = vec4(b.flexible_visual.color);
  return j;
}

}  // namespace

Vec3 equivalent_box(double mass, const Mat3& J) {
  Vec3 d;
  if ((J - Mat3(J.diagonal().asDiagonal())).cwiseAbs().maxCoeff() <= 1e-12 * J.cwiseAbs().maxCoeff()) {
    d = J.diagonal();
  } else {
    Eigen::SelfAdjointEigenSolver<Mat3> es(J);
    d = es.eigenvalues();
  }
  Vec3 e;
  const double m = mass > 0 ? mass : 1.0;
  for (int k = 0; k < 3; ++k) {
    const double a = d[(k + 1) % 3] + d[(k + 2) % 3] - d[k];
    e[k] = 6.0 * a / m;
  }
  const double largest = std::max(e.maxCoeff(), 1e-300);
  const double floor2 = 1e-6 * largest;  // (1e-3 · largest extent)²
  for (int k = 0; k < 3; ++k) e[k] = std::sqrt(std::max(e[k], floor2));
  return e;
}

json model_to_json(const Model& m) {
  const auto meshes = mesh_run_names(m);
  json j = json::object();
  j["format"] = run_format::kModelFormat;
  j["name"] = m.name;
  j["description"] = m.description;
  j["scene_file"] = m.scene_file;
  j["gravity"] = vec(m.gravity);
  const double g = m.gravity.norm();
  j["up"] = g > 0 ? vec(-m.gravity / g) : vec(Vec3::UnitZ());
  j["simulation"] = {{"end_time", m.simulation.end_time},
                     {"frame_rate", m.simulation.frame_rate},
                     {"integrator", m.simulation.integrator},
                     {"tolerance", m.simulation.tolerance}};
  j["bodies"] = json::array();
  for (const auto& b : m.bodies) {
    json jb = json::object();
    jb["name"] = b.name;
    jb["mass"] = b.mass;
    jb["inertia"] = json::array();
    for (int r = 0; r < 3; ++r) jb["inertia"].push_back(json::array({b.J_local(r, 0), b.J_local(r, 1), b.J_local(r, 2)}));
    jb["equivalent_box"] = vec(equivalent_box(b.mass, b.J_local));
    jb["points"] = json::object();
    for (const auto& p : b.points_local) jb["points"][p.first] = vec(p.second);
    jb["visual"] = visuals_json(b.visuals, meshes);
    j["bodies"].push_back(jb);
  }
  j["ground"] = {{"visual", visuals_json(m.ground_visuals, meshes)}};
  j["joints"] = json::array();
  for (const auto& jt : m.joints) {
    j["joints"].push_back({{"name", jt.name},
                           {"type", jt.type},
                           {"body1", body_name(m, jt.body_i)},
                           {"body2", body_name(m, jt.body_j)},
                           {"point1", vec(jt.frame_i.s_local)},
                           {"point2", vec(jt.frame_j.s_local)},
                           {"axis1", vec(jt.frame_i.C_local.col(2))},
                           {"axis2", vec(jt.frame_j.C_local.col(2))}});
  }
  j["forces"] = json::array();
  for (const auto& f : m.forces) {
    json jf = {{"name", f.name}, {"type", f.type}};
    if (f.kind >= 0 && f.params) force_kind(f).to_json(f, m, &jf);
    if (f.visual.radius > 0 || f.visual.turns > 0 || f.visual.has_color) {
      json v = json::object();
      if (f.visual.radius > 0) v["radius"] = f.visual.radius;
      if (f.visual.turns > 0) v["turns"] = f.visual.turns;
      if (f.visual.has_color) v["color"] = color_hex(f.visual.color);
      jf["visual"] = v;
    }
    j["forces"].push_back(jf);
  }
  j["flexible_bodies"] = json::array();
  for (const auto& b : m.bodies)
    if (b.flexible) j["flexible_bodies"].push_back(flexible_json(b));
  j["roads"] = roads_to_json(m.roads);
  j["render"] = to_json(m.render);
  return j;
}

json columns_json(const Model& m, const std::vector<run_format::Column>& outputs) {
  auto column = [](const std::string& name, const std::string& unit, const std::string& quantity) {
    return json{{"name", name}, {"unit", unit}, {"quantity", quantity}};
  };
  json traj = json::array({column("t", "s", "time")});
  // In the order run_writer.cc writes them: poses, each flexible body's modal coordinates after its
  // pose, the scene's states, the force elements' own states.
  for (const auto& b : m.bodies) {
    for (int k = 0; k < 7; ++k)
      traj.push_back(column(run_format::pose_column(b.name, k), run_format::kPoseUnits[k], k < 3 ? "position" : "Euler parameter"));
    for (int k = 0; k < b.num_modes(); ++k) traj.push_back(column(run_format::modal_column(b.name, k), "", "modal coordinate"));
  }
  for (const auto& s : m.states) traj.push_back(column(s.name, "", "state"));
  for (const auto& f : m.forces)
    for (const auto& s : f.states) traj.push_back(column(f.name + "." + s.name, "", "state"));
  json out = json::array({column("t", "s", "time")});
  for (const auto& c : outputs) out.push_back(column(c.name, c.unit, c.quantity));
  return json{{"trajectory.csv", traj}, {"outputs.csv", out}};
}

void copy_meshes(const Model& m, const fs::path& run_dir) {
  const auto meshes = mesh_run_names(m);
  if (meshes.empty()) return;
  std::error_code ec;
  auto copy = [&](const fs::path& from, const fs::path& to) {
    fs::create_directories(to.parent_path(), ec);
    if (ec) throw InputError(to.parent_path().string() + ": cannot create: " + ec.message());
    fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
    if (ec) throw InputError(from.string() + ": cannot copy into the run directory: " + ec.message());
  };
  for (const auto& mesh : meshes) {
    const fs::path to = run_dir / mesh.second;
    copy(mesh.first, to);
    std::string problem;   // the scene reader has checked these exist (common/mesh_file.h)
    for (const auto& dep : mesh_dependencies(mesh.first, &problem))
      copy(fs::path(mesh.first).parent_path() / dep, to.parent_path() / dep);
  }
}

}  // namespace gimbal
