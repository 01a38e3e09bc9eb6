#include "render/road_reader.h"

#include <cmath>
#include <limits>

#include "render/json_reader.h"

namespace gimbal::render {
namespace {

using nlohmann::json;

// An obstacle's ξ extent from its type, at, length and top: a bump or pothole spans its diameter,
// a ramp rises over `length`, stays up for `top` and comes down over `length` (top null: stays up).
RoadObstacleSpec read_obstacle(const JsonReader& r, const json& o, const std::string& where) {
  if (!o.is_object()) r.bad(where, "expected an object");
  RoadObstacleSpec s;
  if (!o.contains("type") || !o["type"].is_string()) r.bad(where + ".type", "expected a string");
  s.type = o["type"].get<std::string>();
  const double at = r.number(o.value("at", json()), where + ".at");
  const double length = o.contains("length") ? r.number(o["length"], where + ".length") : 0.0;
  const json top = o.value("top", json());
  s.from = at;
  if (s.type == "bump" || s.type == "pothole") s.to = at + length;
  else if (s.type == "ramp" || s.type == "step")
    s.to = top.is_null() ? std::numeric_limits<double>::infinity() : at + 2 * length + r.number(top, where + ".top");
  else r.bad(where + ".type", "unknown obstacle type \"" + s.type + "\"");
  const json lat = o.value("lateral", json());
  if (lat.is_array() && lat.size() == 2) {
    if (!lat[0].is_null()) s.lateral_min = r.number(lat[0], where + ".lateral");
    if (!lat[1].is_null()) s.lateral_max = r.number(lat[1], where + ".lateral");
  }
  return s;
}

}  // namespace

RoadSpec read_road(const json& j, const std::string& where, const std::filesystem::path& file) {
  const JsonReader r{file};
  if (!j.is_object()) r.bad(where, "expected an object");
  RoadSpec s;
  s.name = j.contains("name") && j["name"].is_string() ? j["name"].get<std::string>() : where;
  if (j.contains("origin")) s.origin = r.vec3(j["origin"], where + ".origin");
  if (j.contains("axes")) {
    const json& a = j["axes"];
    if (!a.is_array() || a.size() != 3) r.bad(where + ".axes", "expected 3 axes [ξ, η, ζ]");
    for (int c = 0; c < 3; ++c) s.axes.col(c) = r.vec3(a[size_t(c)], where + ".axes");
  }
  const json surf = j.value("surface", json());
  if (!surf.is_object()) r.bad(where + ".surface", "expected {xi, eta, height}");
  s.xi = r.increasing(surf.value("xi", json()), where + ".surface.xi");
  s.eta = r.increasing(surf.value("eta", json()), where + ".surface.eta");
  const json h = surf.value("height", json());
  if (!h.is_array() || h.size() != s.xi.size()) r.bad(where + ".surface.height", "expected one row per xi");
  for (const json& row : h) {
    if (!row.is_array() || row.size() != s.eta.size())
      r.bad(where + ".surface.height", "expected one value per eta in each row");
    for (const json& v : row) s.height.push_back(r.number(v, where + ".surface.height"));
  }
  const json obs = j.value("obstacles", json::array());
  if (!obs.is_array()) r.bad(where + ".obstacles", "expected an array");
  for (size_t k = 0; k < obs.size(); ++k)
    s.obstacles.push_back(read_obstacle(r, obs[k], where + ".obstacles[" + std::to_string(k) + "]"));
  return s;
}

}  // namespace gimbal::render
