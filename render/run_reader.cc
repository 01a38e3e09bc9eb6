#include "render/run_reader.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/errors.h"
#include "common/math/euler_params.h"
#include "common/render_settings.h"
#include "common/run_format.h"
#include "render/json_reader.h"
#include "render/road_reader.h"

namespace gimbal::render {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

[[noreturn]] void fail(const fs::path& file, const std::string& what) {
  throw RenderError(file.string() + ": " + what);
}


// A point given as [x,y,z] or as the name of one of the body's points.
Vec3 read_point(const JsonReader& r, const json& j, const std::string& where, const BodySpec* body) {
  if (j.is_string()) {
    if (body) {
      const auto it = body->points.find(j.get<std::string>());
      if (it != body->points.end()) return it->second;
    }
    r.bad(where, "unknown point \"" + j.get<std::string>() + "\"");
  }
  return r.vec3(j, where);
}

VisualSpec read_visual(const JsonReader& r, const json& v, const std::string& where, const fs::path& run_dir) {
  VisualSpec s;
  if (!v.is_object()) r.bad(where, "expected an object");
  s.shape = r.string(v.value("shape", json()), where + ".shape");
  bool known = false;
  for (const auto& k : known_shapes()) known = known || s.shape == k;
  if (!known) r.bad(where + ".shape", "unknown shape \"" + s.shape + "\"");
  if (v.contains("size")) {
    const json& z = v["size"];
    if (z.is_array() && z.size() == 2) {
      s.size = Vec3(r.number(z[0], where + ".size"), r.number(z[1], where + ".size"), 0);
    } else {
      s.size = r.vec3(z, where + ".size");
    }
  }
  if (v.contains("radius")) s.radius = r.number(v["radius"], where + ".radius");
  if (v.contains("length")) s.length = r.number(v["length"], where + ".length");
  if (v.contains("scale")) {
    const json& z = v["scale"];
    s.scale = z.is_number() ? Vec3::Constant(r.number(z, where + ".scale")) : r.vec3(z, where + ".scale");
  }
  if (v.contains("position")) s.position = r.vec3(v["position"], where + ".position");
  if (v.contains("orientation")) {
    s.orientation = r.vec4(v["orientation"], where + ".orientation");
    if (s.orientation.norm() < 1e-12) r.bad(where + ".orientation", "zero Euler parameters");
    s.orientation.normalize();
  }
  if (v.contains("color")) {
    s.color = r.color(v["color"], where + ".color");
    s.has_color = true;
  }
  if (s.shape == "mesh") {
    const fs::path f = r.string(v.value("file", json()), where + ".file");
    s.file = f.is_absolute() ? f : run_dir / f;
  }
  return s;
}

// A body by name (null: the ground or none).
using BodyOf = std::function<const BodySpec*(const std::string&)>;

// forces[i]: drawn by its generic "draw" (helix, line, none) when given, else by its type.
ForceSpec read_force(const JsonReader& r, const json& f, const std::string& where, const BodyOf& body_of) {
  if (!f.is_object()) r.bad(where, "expected an object");
  ForceSpec s;
  s.name = f.value("name", where);
  s.type = f.contains("type") ? r.string(f["type"], where + ".type") : std::string();
  s.body1 = f.contains("body1") ? r.string(f["body1"], where + ".body1") : f.value("body", std::string("ground"));
  s.body2 = f.contains("body2") ? r.string(f["body2"], where + ".body2") : std::string();
  if (f.contains("draw")) {
    const auto d = parse_force_draw(r.string(f["draw"], where + ".draw"));
    if (!d) r.bad(where + ".draw", "expected \"helix\", \"line\" or \"none\"");
    s.draw = *d;
    if (s.draw != ForceDraw::kNone && (s.body2.empty() || !f.contains("point1") || !f.contains("point2")))
      r.bad(where, "a force drawn as a " + f["draw"].get<std::string>() + " needs body1, point1, body2 and point2");
  } else {
    s.draw = force_draw_for_type(s.type).value_or(ForceDraw::kNone);
    if (s.body2.empty()) s.draw = ForceDraw::kNone;
  }
  if (f.contains("point1")) s.point1 = read_point(r, f["point1"], where + ".point1", body_of(s.body1));
  if (f.contains("point2")) s.point2 = read_point(r, f["point2"], where + ".point2", body_of(s.body2));
  if (f.contains("radius")) s.radius = r.number(f["radius"], where + ".radius");   // before "visual"
  if (f.contains("visual")) {
    const json& v = f["visual"];
    if (!v.is_object()) r.bad(where + ".visual", "expected {radius, turns, color}");
    if (v.contains("radius")) s.radius = r.number(v["radius"], where + ".visual.radius");
    if (v.contains("turns")) s.turns = r.number(v["turns"], where + ".visual.turns");
    if (v.contains("color")) {
      if (v["color"].is_string()) {
        const auto b = parse_background(v["color"].get<std::string>());
        if (!b || b->kind != Background::kColor) r.bad(where + ".visual.color", "expected \"#rrggbb\" or [r, g, b(, a)]");
        s.color = Rgba(b->color.x(), b->color.y(), b->color.z(), 1.0);
      } else {
        s.color = r.color(v["color"], where + ".visual.color");
      }
    }
  }
  if (s.radius < 0 || s.turns < 0) r.bad(where + ".visual", "radius and turns must be >= 0");
  return s;
}

// The render block through the one definition of the settings (common/render_settings.h), then
// the names in it checked against this model: follow bodies, trail bodies and points.
void read_render_block(const JsonReader& r, const json& m, RunData& run) {
  try {
    run.render = render_settings_from_json(m.value("render", json::object()));
  } catch (const RenderSettingsError& e) {
    r.bad(e.field, e.message);
  }
  for (const auto& [name, c] : run.render.cameras)
    if (!c.follow.empty() && run.body_index(c.follow) < 0)
      r.bad("render.cameras." + name + ".follow", "unknown body \"" + c.follow + "\"");
  for (size_t i = 0; i < run.render.trails.size(); ++i) {
    const TrailSetting& t = run.render.trails[i];
    const std::string w = "render.trails[" + std::to_string(i) + "]";
    TrailSpec ts;
    ts.body = run.body_index(t.body);
    if (ts.body < 0) r.bad(w + ".body", "unknown body \"" + t.body + "\"");
    ts.point = t.point_name.empty() ? t.point : read_point(r, json(t.point_name), w + ".point", &run.bodies[size_t(ts.body)]);
    if (t.color) ts.color = *t.color;
    run.trails.push_back(ts);
  }
}

// "columns": {"trajectory.csv": [{name, unit, quantity}...], "outputs.csv": [...]}.
void read_columns(const JsonReader& r, const json& c, RunData& run) {
  if (!c.is_object()) r.bad("columns", "expected {\"trajectory.csv\": [...], \"outputs.csv\": [...]}");
  for (const auto& [file, list] : c.items()) {
    if (!list.is_array()) r.bad("columns." + file, "expected a list of {name, unit}");
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string w = "columns." + file + "[" + std::to_string(i) + "]";
      if (!list[i].is_object()) r.bad(w, "expected {name, unit}");
      const std::string name = r.string(list[i].value("name", json()), w + ".name");
      ColumnInfo info;
      if (list[i].contains("unit")) info.unit = r.string(list[i]["unit"], w + ".unit");
      if (list[i].contains("quantity")) info.quantity = r.string(list[i]["quantity"], w + ".quantity");
      run.columns[name] = info;
    }
  }
}

}  // namespace

const std::vector<std::string>& known_shapes() {
  static const std::vector<std::string> shapes = {"box",   "sphere", "ellipsoid", "cylinder", "capsule",
                                                  "cone",  "plane",  "helix",     "line",     "mesh"};
  return shapes;
}

std::optional<ForceDraw> parse_force_draw(const std::string& d) {
  if (d == "helix") return ForceDraw::kHelix;
  if (d == "line") return ForceDraw::kLine;
  if (d == "none") return ForceDraw::kNone;
  return std::nullopt;
}

std::optional<ForceDraw> force_draw_for_type(const std::string& type) {
  if (type == "spring-damper" || type == "spring") return ForceDraw::kHelix;
  if (type == "string" || type == "rope" || type == "cable") return ForceDraw::kLine;
  if (type == "torsional-spring-damper" || type == "force" || type == "torque") return ForceDraw::kNone;
  return std::nullopt;
}

std::optional<JointMarker> joint_marker_for_type(const std::string& type) {
  if (type == "revolute" || type == "cylindrical" || type == "screw" || type == "translational")
    return JointMarker::kAxis;
  if (type == "distance") return JointMarker::kLine;
  if (type == "spherical" || type == "universal" || type == "fixed") return JointMarker::kPoint;
  return std::nullopt;
}

bool joint_bounds_distance(const std::string& type) {
  return type == "revolute" || type == "spherical" || type == "universal" || type == "fixed" || type == "distance";
}

int RunData::body_index(const std::string& n) const {
  for (size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == n) return static_cast<int>(i);
  return -1;
}

namespace {

// model.json's header: name, description, up (or gravity), frame rate.
void read_header(const JsonReader& r, const json& m, RunData& run) {
  if (!m.is_object()) r.bad("top level", "expected an object");
  if (m.contains("format") && m["format"] != run_format::kModelFormat)
    r.bad("format", std::string("expected \"") + run_format::kModelFormat + "\", found " + m["format"].dump());
  if (m.contains("name")) run.name = r.string(m["name"], "name");
  if (m.contains("description") && m["description"].is_string()) run.description = m["description"];
  if (m.contains("up")) {
    run.up = r.vec3(m["up"], "up");
  } else if (m.contains("gravity")) {
    const Vec3 g = r.vec3(m["gravity"], "gravity");
    if (g.norm() > 0) run.up = -g;
  }
  if (run.up.norm() < 1e-12) r.bad("up", "zero vector");
  run.up.normalize();
  if (m.contains("simulation") && m["simulation"].contains("frame_rate"))
    run.frame_rate = r.number(m["simulation"]["frame_rate"], "simulation.frame_rate");
}

// The bodies (name, points, visuals) and the ground's visuals.
void read_bodies(const JsonReader& r, const json& m, const fs::path& dir, RunData& run) {
  const json bodies = m.value("bodies", json::array());
  if (!bodies.is_array()) r.bad("bodies", "expected an array");
  for (size_t i = 0; i < bodies.size(); ++i) {
    const json& b = bodies[i];
    const std::string where = "bodies[" + std::to_string(i) + "]";
    BodySpec s;
    s.name = r.string(b.value("name", json()), where + ".name");
    if (b.contains("equivalent_box")) s.equivalent_box = r.vec3(b["equivalent_box"], where + ".equivalent_box");
    if (b.contains("points") && b["points"].is_object())
      for (const auto& [k, v] : b["points"].items()) s.points[k] = r.vec3(v, where + ".points." + k);
    const json vis = b.value("visual", json::array());
    for (size_t k = 0; k < vis.size(); ++k)
      s.visuals.push_back(read_visual(r, vis[k], where + ".visual[" + std::to_string(k) + "]", dir));
    run.bodies.push_back(std::move(s));
  }
  if (m.contains("ground") && m["ground"].contains("visual")) {
    const json& vis = m["ground"]["visual"];
    for (size_t k = 0; k < vis.size(); ++k)
      run.ground_visuals.push_back(read_visual(r, vis[k], "ground.visual[" + std::to_string(k) + "]", dir));
  }
}

JointSpec read_joint(const JsonReader& r, const json& j, size_t i, const BodyOf& body_of) {
  const std::string where = "joints[" + std::to_string(i) + "]";
  JointSpec s;
  s.name = j.value("name", "joint" + std::to_string(i));
  s.type = j.value("type", "");
  s.body1 = j.value("body1", "ground");
  s.body2 = j.value("body2", "ground");
  if (j.contains("point1")) s.point1 = read_point(r, j["point1"], where + ".point1", body_of(s.body1));
  if (j.contains("point2")) s.point2 = read_point(r, j["point2"], where + ".point2", body_of(s.body2));
  if (j.contains("axis1") && j["axis1"].is_array()) s.axis1 = r.vec3(j["axis1"], where + ".axis1");
  if (j.contains("axis2") && j["axis2"].is_array()) s.axis2 = r.vec3(j["axis2"], where + ".axis2");
  return s;
}

// modes[] or rotations[] of a flexible body: per mode, one vector per node.
std::vector<std::vector<Vec3>> per_mode_node_vectors(const JsonReader& r, const json& list, const std::string& where,
                                                     size_t nodes, const char* vector) {
  std::vector<std::vector<Vec3>> out;
  for (size_t k = 0; k < list.size(); ++k) {
    const std::string w = where + "[" + std::to_string(k) + "]";
    if (!list[k].is_array() || list[k].size() != nodes)
      r.bad(w, std::string("expected one ") + vector + " per node (" + std::to_string(nodes) + ")");
    std::vector<Vec3> v;
    for (size_t n = 0; n < nodes; ++n) v.push_back(r.vec3(list[k][n], w));
    out.push_back(std::move(v));
  }
  return out;
}

// A flexible body: nodes, elements (node pairs), mode shapes (one displacement per node).
FlexSpec read_flexible(const JsonReader& r, const json& f, const std::string& where, const RunData& run) {
  FlexSpec s;
  s.name = r.string(f.value("name", json()), where + ".name");
  s.frame_body = f.value("body", run.body_index(s.name) >= 0 ? s.name : std::string());
  if (s.frame_body == "ground") s.frame_body.clear();
  const json nodes = f.value("nodes", json::array());
  for (size_t k = 0; k < nodes.size(); ++k) s.nodes.push_back(r.vec3(nodes[k], where + ".nodes[" + std::to_string(k) + "]"));
  const json elems = f.value("elements", json::array());
  for (size_t k = 0; k < elems.size(); ++k) {
    const std::string w = where + ".elements[" + std::to_string(k) + "]";
    if (!elems[k].is_array() || elems[k].size() < 2) r.bad(w, "expected [a, b] node indices");
    const int a = static_cast<int>(r.number(elems[k][0], w)), b = static_cast<int>(r.number(elems[k][1], w));
    if (a < 0 || b < 0 || a >= static_cast<int>(s.nodes.size()) || b >= static_cast<int>(s.nodes.size()))
      r.bad(w, "node index out of range");
    s.elements.emplace_back(a, b);
  }
  s.modes = per_mode_node_vectors(r, f.value("modes", json::array()), where + ".modes", s.nodes.size(), "[dx,dy,dz]");
  s.rotations = per_mode_node_vectors(r, f.value("rotations", json::array()), where + ".rotations", s.nodes.size(),
                                      "[rx,ry,rz]");
  if (!s.rotations.empty() && s.rotations.size() != s.modes.size())
    r.bad(where + ".rotations", "expected one list per mode (" + std::to_string(s.modes.size()) + ")");
  if (f.contains("radius")) s.radius = r.number(f["radius"], where + ".radius");
  if (f.contains("color")) s.color = r.color(f["color"], where + ".color");
  return s;
}

// trajectory.csv (a pose per body, the modal coordinates) and outputs.csv (optional).
void read_tables(const fs::path& dir, RunData& run) {
  run.trajectory = read_csv(dir / "trajectory.csv", /*allow_truncated_last_line=*/true);
  const Table& tr = run.trajectory;
  if (tr.require("t") != 0) fail(tr.file, "first column must be t");
  for (const auto& b : run.bodies)
    for (int k = 0; k < 7; ++k) tr.require(run_format::pose_column(b.name, k));
  for (const auto& f : run.flexible)
    for (size_t k = 0; k < f.modes.size(); ++k) tr.require(run_format::modal_column(f.name, static_cast<int>(k)));
  if (tr.rows == 0) fail(tr.file, "no frames (header only)");
  if (!tr.warning.empty()) run.warnings.push_back(tr.warning);

  const fs::path outputs = dir / "outputs.csv";
  if (!fs::exists(outputs)) return;
  run.outputs = read_csv(outputs, true);
  if (!run.outputs->warning.empty()) run.warnings.push_back(run.outputs->warning);
  if (run.outputs->rows < tr.rows)
    run.warnings.push_back(outputs.string() + ": " + std::to_string(run.outputs->rows) + " rows, trajectory.csv " +
                           std::to_string(tr.rows) + ": the last frames have the last outputs");
}

// summary.json (optional): how the run ended.
void read_summary(const fs::path& dir, RunData& run) {
  const fs::path summary = dir / "summary.json";
  run.status = "unknown";
  if (!fs::exists(summary)) return;
  std::ifstream sin(summary);
  try {
    const json s = json::parse(sin);
    if (!s.is_object()) fail(summary, "expected an object");
    run.status = s.contains("status") && s["status"].is_string() ? s["status"].get<std::string>() : "unknown";
    if (s.contains("error") && s["error"].is_string()) run.error = s["error"];
    for (const char* key : {"failed_at", "interrupted_at"})
      if (s.contains(key) && s[key].is_number()) run.stopped_at = s[key].get<double>();
  } catch (const json::exception& e) {
    fail(summary, std::string("not valid JSON: ") + e.what());
  }
}

RunData read_run_files(const fs::path& dir) {
  RunData run;
  run.dir = dir;
  if (!fs::is_directory(dir)) fail(dir, "not a run directory (no such folder)");
  const fs::path model_file = dir / "model.json";
  std::ifstream in(model_file);
  if (!in) fail(model_file, "missing (is this a run directory written by gimbal simulate?)");
  json m;
  try {
    m = json::parse(in);
  } catch (const json::parse_error& e) {
    fail(model_file, std::string("not valid JSON: ") + e.what());
  }
  const JsonReader r{model_file};
  read_header(r, m, run);
  read_bodies(r, m, dir, run);
  const BodyOf body_of = [&](const std::string& name) -> const BodySpec* {
    const int i = run.body_index(name);
    return i < 0 ? nullptr : &run.bodies[static_cast<size_t>(i)];
  };
  const json joints = m.value("joints", json::array());
  for (size_t i = 0; i < joints.size(); ++i) run.joints.push_back(read_joint(r, joints[i], i, body_of));
  const json forces = m.value("forces", json::array());
  for (size_t i = 0; i < forces.size(); ++i)
    run.forces.push_back(read_force(r, forces[i], "forces[" + std::to_string(i) + "]", body_of));
  const json flex = m.value("flexible_bodies", json::array());
  for (size_t i = 0; i < flex.size(); ++i)
    run.flexible.push_back(read_flexible(r, flex[i], "flexible_bodies[" + std::to_string(i) + "]", run));
  const json roads = m.value("roads", json::array());
  for (size_t i = 0; i < roads.size(); ++i) run.roads.push_back(read_road(roads[i], "roads[" + std::to_string(i) + "]", model_file));
  read_render_block(r, m, run);
  if (m.contains("columns")) read_columns(r, m["columns"], run);
  read_tables(dir, run);
  read_summary(dir, run);
  return run;
}

}  // namespace

RunData read_run(const fs::path& dir) {
  try {
    return read_run_files(dir);
  } catch (const json::exception& e) {  // a shape the typed readers did not expect: still names the file
    throw RenderError((dir / "model.json").string() + ": unexpected structure (" + e.what() + ")");
  }
}

PoseTable::PoseTable(const RunData& run) : run_(&run) {
  for (const auto& b : run.bodies) {
    std::array<int, 7> c{};
    for (int k = 0; k < 7; ++k) c[k] = run.trajectory.require(run_format::pose_column(b.name, k));
    cols_.push_back(c);
  }
  for (const auto& f : run.flexible) {
    std::vector<int> cols;
    for (size_t k = 0; k < f.modes.size(); ++k) cols.push_back(run.trajectory.require(run_format::modal_column(f.name, static_cast<int>(k))));
    modal_cols_.push_back(std::move(cols));
  }
}

Pose PoseTable::pose(int body, int frame) const {
  Pose p;
  if (body < 0) return p;
  const Table& t = run_->trajectory;
  const auto& c = cols_[body];
  p.r = Vec3(t.at(frame, c[0]), t.at(frame, c[1]), t.at(frame, c[2]));
  Vec4 e(t.at(frame, c[3]), t.at(frame, c[4]), t.at(frame, c[5]), t.at(frame, c[6]));
  const double n = e.norm();
  if (n > 1e-12) e /= n;
  else e = Vec4(1, 0, 0, 0);
  p.A = rotation_matrix(e);
  return p;
}

Pose PoseTable::pose(const std::string& body, int frame) const {
  return pose(body.empty() || body == "ground" ? -1 : run_->body_index(body), frame);
}

double PoseTable::modal(int flex, int mode, int frame) const {
  return run_->trajectory.at(frame, modal_cols_[flex][mode]);
}

}  // namespace gimbal::render
