// The scene's `roads:` list (docs/scene_format.md, "Roads"): surfaces in the global frame whose up
// is −gravity, a flat base, a longitudinal profile ξ → ζ or a height grid (ξ, η) → ζ (a table of
// `tables:` or a file, whose problems are reported at the file's own line), plus obstacles along ξ.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>

#include "solver/models/table_csv.h"
#include "solver/spec/scene_parts.h"

namespace gimbal {

namespace {

using models::Obstacle;
using models::ObstacleType;

const std::vector<std::string> kRoadKeys = {"name", "origin", "direction", "profile", "profile_file", "grid_file",
                                            "interpolation", "extrapolation", "obstacles", "along", "across"};

// A positive (or, with allow_zero, non-negative) number at key.
std::optional<double> positive(SceneReader& r, const YAML::Node& n, const char* key, const std::string& what,
                               bool allow_zero = false) {
  const auto v = r.number(n[key], what + " " + key);
  if (!v) return std::nullopt;
  if (*v < 0 || (*v == 0 && !allow_zero)) {
    r.error(n[key], what + ": " + key + " must be " + (allow_zero ? ">= 0" : "> 0") + " (m)");
    return std::nullopt;
  }
  return v;
}

// [a, b] with a < b.
std::optional<std::pair<double, double>> interval(SceneReader& r, const YAML::Node& n, const std::string& what) {
  const auto v = r.numbers(n, what, 2, 2);
  if (!v) return std::nullopt;
  if (!((*v)[0] < (*v)[1])) {
    r.error(n, what + ": expected [from, to] with from < to (m)");
    return std::nullopt;
  }
  return std::make_pair((*v)[0], (*v)[1]);
}

// One obstacle: {type: bump|pothole|ramp|step, at, ...} (the keys each type needs).
std::optional<Obstacle> read_obstacle(SceneReader& r, const YAML::Node& n, const std::string& what) {
  if (!n.IsMap()) {
    r.error(n, what + ": expected a map {type: bump|pothole|ramp|step, at: ..., ...}");
    return std::nullopt;
  }
  if (!r.require(n, "type", what)) return std::nullopt;
  const auto type = r.string(n["type"], what + " type");
  if (!type) return std::nullopt;
  Obstacle o;
  std::vector<std::string> keys = {"type", "at", "lateral"};
  std::vector<const char*> required = {"at"};
  if (*type == "bump") {
    o.type = ObstacleType::kBump;
    keys.insert(keys.end(), {"height", "diameter"});
    required.insert(required.end(), {"height", "diameter"});
  } else if (*type == "pothole") {
    o.type = ObstacleType::kPothole;
    keys.insert(keys.end(), {"depth", "diameter", "shape"});
    required.insert(required.end(), {"depth", "diameter"});
  } else if (*type == "ramp" || *type == "step") {
    o.type = ObstacleType::kRamp;
    keys.insert(keys.end(), {"height", "top"});
    required.push_back("height");
    if (*type == "ramp") {
      keys.push_back("length");
      required.push_back("length");
    }
  } else {
    const std::vector<std::string> types = {"bump", "pothole", "ramp", "step"};
    r.error(n["type"], what + ": type '" + *type + "' is not one of: bump, pothole, ramp, step" +
                           did_you_mean(*type, types));
    return std::nullopt;
  }
  r.check_map(n, what + " (" + *type + ")", keys);
  bool ok = true;
  for (const char* key : required) ok = r.require(n, key, what + " (" + *type + ")") && ok;
  if (!ok) return std::nullopt;
  const auto at = r.number(n["at"], what + " at");
  ok = at.has_value();
  o.at = at.value_or(0);
  if (o.type == ObstacleType::kBump || o.type == ObstacleType::kRamp) {
    const auto h = r.number(n["height"], what + " height");
    ok = ok && h;
    o.height = h.value_or(0);
    if (h && *h == 0) r.error(n["height"], what + ": height must not be 0 (m; < 0 for a dip)");
  }
  if (o.type == ObstacleType::kPothole) {
    const auto d = positive(r, n, "depth", what);
    ok = ok && d;
    o.height = d.value_or(0);
    if (n["shape"]) {
      const auto shape = r.string(n["shape"], what + " shape");
      if (shape && *shape == "cosine") o.cosine = true;
      else if (shape && *shape != "box")
        r.error(n["shape"], what + ": shape must be 'box' (vertical walls) or 'cosine', got '" + *shape + "'");
    }
  }
  if (n["diameter"]) {
    const auto d = positive(r, n, "diameter", what);
    ok = ok && d;
    o.length = d.value_or(0);
  }
  if (n["length"]) {
    const auto l = positive(r, n, "length", what, /*allow_zero=*/true);
    ok = ok && l;
    o.length = l.value_or(0);
  }
  if (n["top"]) {
    const auto t = positive(r, n, "top", what, /*allow_zero=*/true);
    ok = ok && t;
    o.top = t.value_or(0);
  }
  if (n["lateral"]) {
    const auto lat = interval(r, n["lateral"], what + " lateral");
    ok = ok && lat;
    if (lat) std::tie(o.lateral_min, o.lateral_max) = *lat;
  }
  if (!ok) return std::nullopt;
  return o;
}

// ξ where the obstacle ends (the far edge of a ramp's descent; a raised ramp: its plateau's start).
double obstacle_end(const Obstacle& o) {
  if (o.type != ObstacleType::kRamp) return o.at + o.length;
  return std::isfinite(o.top) ? o.at + 2 * o.length + o.top : o.at + o.length;
}

// The drawn extent when the scene gives none: the base's own range (profile, grid), else the
// obstacles with 5 m before and after, at least [-10, 10] along and [-2, 2] across.
void default_extent(models::NamedRoad* road, const models::Curve* profile, const models::Grid* grid,
                    const std::vector<Obstacle>& obstacles) {
  double a0 = -10, a1 = 10, c0 = -2, c1 = 2;
  if (profile) {
    a0 = profile->x().front();
    a1 = profile->x().back();
  } else if (grid) {
    a0 = grid->x().front();
    a1 = grid->x().back();
    c0 = grid->y().front();
    c1 = grid->y().back();
  }
  for (const Obstacle& o : obstacles) {
    if (!profile && !grid) {
      a0 = std::min(a0, o.at - 5);
      a1 = std::max(a1, obstacle_end(o) + (std::isfinite(o.top) || o.type != ObstacleType::kRamp ? 5 : 10));
    }
    if (!grid && std::isfinite(o.lateral_min)) c0 = std::min(c0, o.lateral_min - 1);
    if (!grid && std::isfinite(o.lateral_max)) c1 = std::max(c1, o.lateral_max + 1);
  }
  road->along[0] = a0;
  road->along[1] = a1;
  road->across[0] = c0;
  road->across[1] = c1;
}

// The base of a road: a table of `tables:` (profile: name), a curve file (profile_file) or a grid
// file (grid_file). Sets *curve or *grid; false when reported.
bool read_base(SceneReader& r, const YAML::Node& n, const std::string& what, const std::string& scene_dir,
               const std::vector<models::NamedTable>& tables, models::NamedRoad* road,
               std::shared_ptr<const models::Curve>* curve, std::shared_ptr<const models::Grid>* grid) {
  int given = 0;
  for (const char* key : {"profile", "profile_file", "grid_file"}) given += n[key] ? 1 : 0;
  if (given > 1) {
    r.error(n, what + ": give one of profile (flat or a table name), profile_file, grid_file");
    return false;
  }
  if (n["interpolation"] && !n["profile_file"])
    r.error(n["interpolation"], what + ": interpolation is for a profile_file (a table of tables: has its own)");
  if (n["extrapolation"] && !n["profile_file"] && !n["grid_file"])
    r.error(n["extrapolation"], what + ": extrapolation is for a profile_file or grid_file");
  if (n["profile"]) {
    const auto name = r.string(n["profile"], what + " profile");
    if (!name) return false;
    if (*name == "flat") return true;
    std::vector<std::string> known = {"flat"};
    for (const auto& t : tables) {
      known.push_back(t.name);
      if (t.name != *name) continue;
      road->base = t.grid ? "grid" : "profile";
      road->source = t.name;
      *curve = t.curve;
      *grid = t.grid;
      return true;
    }
    r.error(n["profile"], what + ": profile '" + *name + "' is neither 'flat' nor a table of tables:" +
                              did_you_mean(*name, known));
    return false;
  }
  if (!n["profile_file"] && !n["grid_file"]) return true;  // flat
  const bool is_grid = static_cast<bool>(n["grid_file"]);
  const YAML::Node fn = is_grid ? n["grid_file"] : n["profile_file"];
  const auto file = r.string(fn, what + (is_grid ? " grid_file" : " profile_file"));
  if (!file) return false;
  auto interp = models::Interpolation::kLinear;
  auto extrap = models::Extrapolation::kConstant;
  if (n["interpolation"]) {
    const auto s = r.string(n["interpolation"], what + " interpolation").value_or("");
    if (s == "cubic") interp = models::Interpolation::kCubic;
    else if (s == "akima") interp = models::Interpolation::kAkima;
    else if (s != "linear") r.error(n["interpolation"], what + ": interpolation must be linear, cubic or akima");
  }
  if (n["extrapolation"]) {
    const auto s = r.string(n["extrapolation"], what + " extrapolation").value_or("");
    if (s == "linear") extrap = models::Extrapolation::kLinear;
    else if (s != "constant") r.error(n["extrapolation"], what + ": extrapolation must be constant or linear");
  }
  const auto [path, shown] = resolve_scene_file(r, *file, scene_dir);
  road->source = *file;
  std::vector<models::CsvProblem> problems;
  models::TableProblem problem;
  if (is_grid) {
    road->base = "grid";
    models::GridRows rows;
    if (!models::read_grid_file(path, shown, r.loc(fn), &rows, &problems)) {
      for (const auto& p : problems) r.error(p.loc, what + ": " + p.message);
      return false;
    }
    auto g = models::Grid::make(rows.x, rows.y, rows.z, extrap, &problem);
    if (!g) {
      const auto& where = problem.axis == 'y' ? rows.y_where : rows.x_where;
      const bool at = problem.index >= 0 && static_cast<size_t>(problem.index) < where.size() &&
                      (problem.axis == 'x' || problem.axis == 'y');
      r.error(at ? where[static_cast<size_t>(problem.index)] : r.loc(fn), what + ": " + problem.message);
      return false;
    }
    *grid = std::make_shared<const models::Grid>(std::move(*g));
    return true;
  }
  road->base = "profile";
  models::CurveRows rows;
  if (!models::read_curve_file(path, shown, r.loc(fn), &rows, &problems)) {
    for (const auto& p : problems) r.error(p.loc, what + ": " + p.message);
    return false;
  }
  auto c = models::Curve::make(rows.x, rows.y, interp, extrap, &problem);
  if (!c) {
    const bool at = problem.index >= 0 && static_cast<size_t>(problem.index) < rows.where.size();
    r.error(at ? rows.where[static_cast<size_t>(problem.index)] : r.loc(fn), what + ": " + problem.message);
    return false;
  }
  *curve = std::make_shared<const models::Curve>(std::move(*c));
  return true;
}

std::optional<models::NamedRoad> read_road(SceneReader& r, const YAML::Node& n, const std::string& number,
                                           const std::string& scene_dir,
                                           const std::vector<models::NamedTable>& tables, const Vec3& gravity) {
  std::string what = "road " + number;
  if (!r.check_map(n, what, kRoadKeys)) return std::nullopt;
  models::NamedRoad road;
  road.loc = r.loc(n);
  if (!r.require(n, "name", what)) return std::nullopt;
  road.name = r.string(n["name"], what + " name").value_or("");
  what = "road '" + road.name + "'";
  const Vec3 origin = n["origin"] ? r.vec3(n["origin"], what + " origin").value_or(Vec3::Zero()) : Vec3::Zero();
  Vec3 along = Vec3::UnitX();
  if (n["direction"]) {
    along = r.vec3(n["direction"], what + " direction").value_or(along);
    const Vec3 up = gravity.norm() > 0 ? Vec3(-gravity.normalized()) : Vec3::UnitZ();
    if ((along - along.dot(up) * up).norm() < 1e-9 * std::max(1.0, along.norm()))
      r.error(n["direction"], what + ": direction must not be vertical (along gravity); it is the road's ξ axis");
  }
  std::shared_ptr<const models::Curve> curve;
  std::shared_ptr<const models::Grid> grid;
  bool ok = read_base(r, n, what, scene_dir, tables, &road, &curve, &grid);
  std::vector<Obstacle> obstacles;
  if (const YAML::Node obs = n["obstacles"]) {
    if (!obs.IsSequence()) {
      r.error(obs, what + " obstacles: expected a list of {type: bump|pothole|ramp|step, at: ...}");
      ok = false;
    } else {
      for (size_t k = 0; k < obs.size(); ++k) {
        const auto o = read_obstacle(r, obs[k], what + " obstacle " + std::to_string(k + 1));
        if (o) obstacles.push_back(*o);
        else ok = false;
      }
    }
  }
  default_extent(&road, curve.get(), grid.get(), obstacles);
  for (const char* key : {"along", "across"}) {
    if (!n[key]) continue;
    const auto v = interval(r, n[key], what + " " + key);
    if (!v) continue;
    double* out = std::string(key) == "along" ? road.along : road.across;
    out[0] = v->first;
    out[1] = v->second;
  }
  (void)ok;  // a road with errors is still named (the load fails on its errors, not on tires naming it)
  road.profile = curve;
  road.grid = grid;
  const models::RoadFrame frame = models::RoadFrame::from_gravity(gravity, along, origin);
  if (grid) road.road = std::make_shared<const models::Road>(frame, grid, std::move(obstacles));
  else if (curve) road.road = std::make_shared<const models::Road>(frame, curve, std::move(obstacles));
  else road.road = std::make_shared<const models::Road>(frame, std::move(obstacles));
  return road;
}

}  // namespace

std::vector<models::NamedRoad> read_roads(SceneReader& r, const YAML::Node& n, const std::string& scene_dir,
                                          const std::vector<models::NamedTable>& tables, const Vec3& gravity) {
  std::vector<models::NamedRoad> roads;
  if (!n || n.IsNull()) return roads;
  if (!n.IsSequence()) {
    r.error(n, "roads: expected a list (items starting with '- ')");
    return roads;
  }
  for (size_t k = 0; k < n.size(); ++k) {
    auto road = read_road(r, n[k], std::to_string(k + 1), scene_dir, tables, gravity);
    if (!road) continue;
    for (const auto& other : roads)
      if (other.name == road->name) r.error(n[k]["name"], "road '" + road->name + "': the name is used twice");
    roads.push_back(std::move(*road));
  }
  return roads;
}

}  // namespace gimbal
