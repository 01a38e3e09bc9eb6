#include "solver/spec/load_scene.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "common/errors.h"
#include "solver/forces/force_kinds.h"
#include "solver/kinematics/body_kinematics.h"
#include "solver/spec/initial_measures.h"
#include "solver/spec/scene_guard.h"
#include "solver/spec/scene_loader.h"
#include "solver/spec/scene_parts.h"
#include "solver/spec/scene_reader.h"

namespace gimbal {

namespace spec {

namespace fs = std::filesystem;

const std::vector<std::string> kTopKeys = {"format", "name", "description", "parameters", "gravity",
                                           "ground", "bodies", "joints", "forces", "states",
                                           "simulation", "outputs", "render", "tables",
                                           "flexible_bodies", "roads"};

std::string Loader::element_name(const YAML::Node& n, const char* kind, size_t k,
                                 const std::vector<std::string>& taken) {
  std::string name = std::string(kind) + std::to_string(k + 1);
  if (n.IsMap() && n["name"]) {
    if (const auto s = r_.string(n["name"], std::string(kind) + " name")) name = *s;
    for (const auto& t : taken)
      if (t == name) r_.error(n["name"], quoted(kind, name) + ": the name is used twice");
  } else if (n.IsMap()) {
    r_.error(n, std::string(kind) + " " + std::to_string(k + 1) + ": missing required key 'name'");
  }
  return name;
}

void Loader::read_parameters(const YAML::Node& n,
                             const std::vector<std::pair<std::string, double>>& overrides) {
  std::vector<std::string> names;
  if (n && !n.IsMap()) {
    r_.error(n, "parameters: expected a map of name: value");
  } else if (n) {
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string name = it->first.Scalar();
      names.push_back(name);
      const std::string what = "parameter '" + name + "'";
      bool valid = !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_');
      for (char c : name) valid = valid && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
      if (!valid) {
        r_.error(it->first, what + ": a parameter name must be an identifier (letters, digits, _)");
        continue;
      }
      if (name == "t" || name == "l" || name == "ldot" || name == "theta" ||
          name == "thetadot" || name == "pi") {
        r_.error(it->first, what + ": the name is reserved (a variable of expressions)");
        continue;
      }
      double value = 0;
      bool overridden = false;
      for (const auto& o : overrides)
        if (o.first == name) { value = o.second; overridden = true; }
      if (!overridden) {
        const auto v = r_.number(it->second, what);  // may use the parameters above it
        if (!v) continue;
        value = *v;
      }
      m_.parameters.emplace_back(name, value);
      r_.parameter_scope().parameters.emplace_back(name, value);
    }
  }
  for (const auto& o : overrides) {
    bool found = false;
    for (const auto& nm : names) found = found || nm == o.first;
    if (!found) {
      SourceLoc l;
      l.file = r_.file();
      r_.error(l, "--set " + o.first + "=" + num(o.second) + ": the scene has no parameter '" +
                      o.first + "'" + did_you_mean(o.first, names));
    }
  }
}

int Loader::body_ref(const YAML::Node& n, const std::string& what) {
  const auto s = r_.string(n, what);
  if (!s) return -2;
  const int b = m_.body_index(*s);
  if (b == -2) {
    std::vector<std::string> known = body_names_;
    known.push_back("ground");
    r_.error(n, what + ": unknown body '" + *s + "'" + did_you_mean(*s, known));
  }
  return b;
}

std::optional<Vec3> Loader::point_ref(const YAML::Node& n, int body, const std::string& what) {
  std::optional<Vec3> s = named_or_local_point(n, body, what);
  // A point on a flexible body must lie on its beam (checked once its reduced model exists).
  if (s && body >= 0)
    for (const PendingFlexible& p : pending_flexible_)
      if (p.body == body) flexible_points_.push_back({body, *s, r_.loc(n)});
  return s;
}

std::optional<Vec3> Loader::named_or_local_point(const YAML::Node& n, int body, const std::string& what) {
  if (n.IsScalar()) {
    const std::string name = n.Scalar();
    std::vector<std::string> known;
    if (body >= 0) {
      for (const auto& p : m_.bodies[static_cast<size_t>(body)].points_local) {
        if (p.first == name) return p.second;
        known.push_back(p.first);
      }
    }
    r_.error(n, what + ": expected [x, y, z] or the name of a point of body '" +
                    (body >= 0 ? m_.bodies[static_cast<size_t>(body)].name : std::string("ground")) +
                    "'; no point '" + name + "'" + did_you_mean(name, known));
    return std::nullopt;
  }
  return r_.vec3(n, what);
}

void Loader::read_state(const YAML::Node& n) {
  if (n.IsMap() && n["element"]) {
    read_state_element(n);
    return;
  }
  const std::string name = element_name(n, "state", m_.states.size(), state_names_);
  const std::string what = quoted("state", name);
  state_names_.push_back(name);
  ExtraState s;
  s.name = name;
  s.loc = r_.loc(n);
  if (r_.check_map(n, what, {"name", "initial", "rate"})) {
    if (n["initial"]) s.initial = r_.number(n["initial"], what + " initial").value_or(0);
    if (r_.require(n, "rate", what)) s.rate = r_.expr(n["rate"], what + " rate").value_or(Expr::constant(0));
  }
  m_.states.push_back(s);
}

void Loader::read_simulation(const YAML::Node& n) {
  if (!r_.check_map(n, "simulation",
                    {"end_time", "frame_rate", "integrator", "tolerance", "abs_tolerance", "max_step"}))
    return;
  SimulationSettings& s = m_.simulation;
  const auto positive = [&](const char* key, double* out) {
    if (!n[key]) return;
    if (const auto v = r_.number(n[key], std::string("simulation ") + key)) {
      if (*v <= 0) r_.error(n[key], std::string("simulation: ") + key + " must be > 0");
      else *out = *v;
    }
  };
  positive("end_time", &s.end_time);
  positive("frame_rate", &s.frame_rate);
  positive("tolerance", &s.tolerance);
  positive("abs_tolerance", &s.abs_tolerance);
  positive("max_step", &s.max_step);
  if (n["integrator"]) {
    if (const auto v = r_.string(n["integrator"], "simulation integrator")) {
      if (*v != "adams" && *v != "bdf")
        r_.error(n["integrator"], "simulation: integrator must be 'adams' or 'bdf', got '" + *v + "'" +
                                      did_you_mean(*v, {"adams", "bdf"}));
      else s.integrator = *v;
    }
  }
}

void Loader::read_output(const YAML::Node& n) {
  OutputRequest o;
  o.loc = r_.loc(n);
  const std::string what = "output " + std::to_string(++outputs_read_);
  if (!n.IsMap()) {
    r_.error(n, what + ": expected {reaction: joint}, {velocity: body}, {energy: true} or {name: col, value: expr}");
    return;
  }
  if (n["reaction"]) {
    r_.check_map(n, what, {"reaction"});
    o.kind = "reaction";
    if (const auto jn = r_.string(n["reaction"], what + " reaction")) {
      o.name = *jn;
      o.index = m_.joint_index(*jn);
      if (o.index < 0) r_.error(n["reaction"], what + ": unknown joint '" + *jn + "'" + did_you_mean(*jn, joint_names_));
    }
  } else if (n["velocity"]) {
    r_.check_map(n, what, {"velocity"});
    o.kind = "velocity";
    o.index = body_ref(n["velocity"], what + " velocity");
    o.name = n["velocity"].IsScalar() ? n["velocity"].Scalar() : "";
    if (o.index == kGround) r_.error(n["velocity"], what + ": the ground does not move");
  } else if (n["energy"]) {
    r_.check_map(n, what, {"energy"});
    o.kind = "energy";
    if (const auto b = r_.boolean(n["energy"], what + " energy"); b && !*b) return;
  } else if (n["value"] || n["name"]) {
    r_.check_map(n, what, {"name", "value"});
    o.kind = "measure";
    if (r_.require(n, "name", what)) o.name = r_.string(n["name"], what + " name").value_or("");
    if (r_.require(n, "value", what)) o.value = r_.expr(n["value"], what + " value").value_or(Expr::constant(0));
  } else {
    r_.check_map(n, what, {"reaction", "velocity", "energy", "name", "value"});
    r_.error(n, what + ": expected {reaction: joint}, {velocity: body}, {energy: true} or {name: col, value: expr}");
    return;
  }
  m_.outputs.push_back(o);
}

// Compiles every expression field once against the full scope, so errors appear at load, and
// stores its value at t = 0 with the initial state.
void Loader::check_expressions() {
  const ExprScope scope = m_.expr_scope();
  InitialMeasures initial(m_);
  const InitialKinematics initial_bodies(m_);
  ExprContext ctx;
  ctx.measures = &initial;
  // An expression of parameters only becomes a constant (text cleared), so the solver sees e.g. a
  // constant stiffness as such.
  const auto check = [&](Expr& e, const std::string& what, unsigned vars) {
    if (!r_.check_expr(e, what, vars, scope, &ctx) || e.is_constant()) return;
    const ExprNames names = scan_expression(e.text, &scope);
    bool constant = names.measures.empty();
    for (const auto& id : names.free) {
      bool param = id == "pi";
      for (const auto& p : scope.parameters) param = param || p.first == id;
      constant = constant && param;
    }
    if (constant && std::isfinite(e.value)) e.text.clear();
  };
  for (auto& j : m_.joints)
    if (j.has_drive) check(j.drive, quoted("joint", j.name) + " drive", kVarT);
  for (size_t k = 0; k < m_.forces.size(); ++k) {
    ForceElement& f = m_.forces[k];
    if (f.kind < 0 || !force_params_[k]) continue;
    const ForceKind& kind = force_kind(f);
    const std::string what = quoted(f.state_equation ? "state" : "force", f.name);
    ctx = ExprContext();
    ctx.measures = &initial;
    kind.initial_variables(f, initial_bodies.bodies(), &ctx);
    // (the loader's own handle on the parameters: constant expressions are folded in place)
    for (const ExprField& field : kind.expressions(*force_params_[k]))
      check(*field.expr, what + " " + field.key, field.variables);
  }
  ctx = ExprContext();
  ctx.measures = &initial;
  for (auto& s : m_.states) check(s.rate, quoted("state", s.name) + " rate", kVarT | kVarMeasures);
  for (auto& o : m_.outputs)
    if (o.kind == "measure") check(o.value, "output '" + o.name + "' value", kVarT | kVarMeasures);
}

Model Loader::load(const YAML::Node& root, const std::string& file_name,
                   const std::vector<std::pair<std::string, double>>& overrides) {
  m_.scene_file = file_name;
  std::error_code ec;
  const fs::path parent = fs::path(file_name).parent_path();
  m_.scene_dir = fs::absolute(parent.empty() ? fs::path(".") : parent, ec).lexically_normal().string();
  if (!m_.scene_dir.empty() && m_.scene_dir.back() == '/' && m_.scene_dir.size() > 1) m_.scene_dir.pop_back();
  m_.name = fs::path(file_name).stem().string();

  if (!root.IsMap()) {
    r_.error(root, "expected a scene: a map with keys format, name, bodies, joints, ...");
    return m_;
  }
  r_.check_map(root, "scene", kTopKeys);
  if (const YAML::Node f = root["format"]) {
    if (!f.IsScalar() || f.Scalar() != "gimbal-scene/1")
      r_.error(f, "format: expected 'gimbal-scene/1', got '" + (f.IsScalar() ? f.Scalar() : std::string("?")) +
                      "' (this Gimbal reads scene format version 1)");
  }
  if (root["name"]) m_.name = r_.string(root["name"], "name").value_or(m_.name);
  if (root["description"]) m_.description = r_.string(root["description"], "description").value_or("");
  read_parameters(root["parameters"], overrides);
  m_.tables = read_tables(r_, root["tables"], m_.scene_dir);
  if (root["gravity"]) m_.gravity = r_.vec3(root["gravity"], "gravity").value_or(m_.gravity);
  m_.roads = read_roads(r_, root["roads"], m_.scene_dir, m_.tables, m_.gravity);  // scene_roads.cc
  if (const YAML::Node g = root["ground"]) {
    if (r_.check_map(g, "ground", {"visual"}) && g["visual"])
      m_.ground_visuals = read_visuals(r_, g["visual"], "ground visual", m_.scene_dir);
  }
  const auto list = [&](const char* key, auto fn) {
    const YAML::Node n = root[key];
    if (!n || n.IsNull()) return;
    if (!n.IsSequence()) {
      r_.error(n, std::string(key) + ": expected a list (items starting with '- ')");
      return;
    }
    for (size_t k = 0; k < n.size(); ++k) (this->*fn)(n[k]);
  };
  const bool has_flexible = root["flexible_bodies"] && root["flexible_bodies"].IsSequence() && root["flexible_bodies"].size() > 0;
  if (!has_flexible && (!root["bodies"] || !root["bodies"].IsSequence() || root["bodies"].size() == 0)) {
    if (!root["bodies"] || root["bodies"].IsNull() || root["bodies"].IsSequence())
      r_.error(root["bodies"] ? root["bodies"] : root, "scene: needs at least one body (bodies: [...])");
  }
  list("bodies", &Loader::read_body);
  list("flexible_bodies", &Loader::read_flexible_body);
  list("joints", &Loader::read_joint);
  list("forces", &Loader::read_force);
  finish_flexible_bodies();
  list("states", &Loader::read_state);
  check_state_names();
  if (root["simulation"]) read_simulation(root["simulation"]);
  r_.check_frame_count(root["simulation"], m_.simulation.end_time, m_.simulation.frame_rate);
  list("outputs", &Loader::read_output);
  check_expressions();
  m_.render = read_render(r_, root["render"], body_names_);
  return m_;
}

}  // namespace spec

namespace {

Model load_from_text(const std::string& text, const std::string& file_name,
                     const std::vector<std::pair<std::string, double>>& overrides) {
  Diagnostics diag;
  const auto at = [&](const YAML::Mark& mark) {
    SourceLoc l;
    l.file = file_name;
    l.line = mark.line >= 0 ? mark.line + 1 : 0;
    l.column = mark.column >= 0 ? mark.column + 1 : 0;
    return l;
  };
  std::vector<DuplicateKey> duplicates;  // reported by the reader, in context
  if (!check_scene_text(text, file_name, &diag, &duplicates)) diag.throw_if_errors();  // UTF-8, limits
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    diag.error(at(e.mark), "YAML syntax: " + e.msg);
    diag.throw_if_errors();
  }
  spec::Loader loader(file_name, &diag, std::move(duplicates));
  Model m;
  try {
    m = loader.load(root, file_name, overrides);
  } catch (const YAML::Exception& e) {  // a shape the reader did not guard against: still a located error
    diag.error(at(e.mark), "unexpected structure: " + e.msg);
  }
  loader.flush();
  diag.throw_if_errors();
  m.warnings = diag.warnings();
  return m;
}

}  // namespace

Model load_scene(const std::string& path, const std::vector<std::pair<std::string, double>>& overrides) {
  return load_from_text(read_scene_file(path), path, overrides);
}

Model load_scene_from_string(const std::string& text, const std::string& file_name,
                             const std::vector<std::pair<std::string, double>>& overrides) {
  return load_from_text(text, file_name, overrides);
}

}  // namespace gimbal
