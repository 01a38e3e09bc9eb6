// Visual items of bodies and the ground, and orientations and colours (docs/scene_format.md).
#include <cctype>
#include <cmath>
#include <filesystem>

#include "common/math/euler_params.h"
#include "common/mesh_file.h"
#include "solver/spec/scene_parts.h"

namespace gimbal {

namespace {

namespace fs = std::filesystem;

const std::vector<std::string>& kShapes = visual_shapes();

// Rotation taking the local z axis onto the unit vector d.
Vec4 z_onto(const Vec3& d) {
  const Vec3 z = Vec3::UnitZ();
  const Vec3 c = z.cross(d);
  const double s = c.norm(), cosang = z.dot(d);
  if (s < 1e-12) return cosang > 0 ? Vec4(1, 0, 0, 0) : Vec4(0, 1, 0, 0);
  return from_axis_angle(c / s, std::atan2(s, cosang));
}

double positive(SceneReader& r, const YAML::Node& n, const std::string& what) {
  const auto v = r.number(n, what);
  if (!v) return 0;
  if (*v <= 0) r.error(n, what + " must be > 0");
  return *v;
}

}  // namespace

std::optional<Vec4> read_orientation(SceneReader& r, const YAML::Node& n, const std::string& what) {
  if (!r.check_map(n, what, {"axis", "angle", "euler_parameters"})) return std::nullopt;
  if (n["euler_parameters"]) {
    if (n["axis"] || n["angle"]) r.error(n, what + ": give {axis, angle} or {euler_parameters}, not both");
    const auto v = r.numbers(n["euler_parameters"], what + " euler_parameters", 4, 4);
    if (!v) return std::nullopt;
    const Vec4 p((*v)[0], (*v)[1], (*v)[2], (*v)[3]);
    if (p.norm() < 1e-12) {
      r.error(n["euler_parameters"], what + ": euler_parameters have zero length");
      return std::nullopt;
    }
    return p.normalized();
  }
  if (!r.require(n, "axis", what) || !r.require(n, "angle", what)) return std::nullopt;
  const auto a = r.vec3(n["axis"], what + " axis");
  const auto ang = r.number(n["angle"], what + " angle", true);
  if (!a || !ang) return std::nullopt;
  if (a->norm() < 1e-12) {
    r.error(n["axis"], what + ": axis has zero length");
    return std::nullopt;
  }
  return from_axis_angle(a->normalized(), *ang);
}

std::optional<Eigen::Vector4d> read_color(SceneReader& r, const YAML::Node& n, const std::string& what) {
  if (n.IsScalar()) {
    const std::string s = n.Scalar();
    const bool hex = (s.size() == 7 || s.size() == 9) && s[0] == '#' &&
                     s.find_first_not_of("0123456789abcdefABCDEF", 1) == std::string::npos;
    if (!hex) {
      r.error(n, what + ": expected \"#rrggbb\", \"#rrggbbaa\" or [r, g, b(, a)] in 0..1, got '" + s + "'");
      return std::nullopt;
    }
    Eigen::Vector4d c(0, 0, 0, 1);
    for (size_t k = 0; k < (s.size() - 1) / 2; ++k)
      c[static_cast<int>(k)] = std::stoi(s.substr(1 + 2 * k, 2), nullptr, 16) / 255.0;
    return c;
  }
  const auto v = r.numbers(n, what + " (r, g, b(, a) in 0..1)", 3, 4);
  if (!v) return std::nullopt;
  Eigen::Vector4d c(0, 0, 0, 1);
  for (size_t k = 0; k < v->size(); ++k) {
    if ((*v)[k] < 0 || (*v)[k] > 1) {
      r.error(n, what + ": colour components must be in 0..1");
      return std::nullopt;
    }
    c[static_cast<int>(k)] = (*v)[k];
  }
  return c;
}

std::vector<Visual> read_visuals(SceneReader& r, const YAML::Node& n, const std::string& what,
                                 const std::string& scene_dir) {
  std::vector<Visual> out;
  if (!n.IsSequence()) {
    r.error(n, what + ": expected a list of items like '- box: {size: [a, b, c]}'");
    return out;
  }
  for (size_t k = 0; k < n.size(); ++k) {
    const YAML::Node item = n[k];
    const std::string w = what + " " + std::to_string(k + 1);
    std::vector<std::string> allowed = kShapes;
    allowed.insert(allowed.end(), {"color", "position", "orientation"});
    if (!r.check_map(item, w, allowed)) continue;
    std::string shape;
    int count = 0;
    for (const auto& s : kShapes)
      if (item[s]) { shape = s; ++count; }
    if (count != 1) {
      r.error(item, w + ": expected exactly one shape (box, sphere, ellipsoid, cylinder, capsule, cone, helix, "
                        "plane, mesh)");
      continue;
    }
    Visual v;
    v.shape = shape;
    const YAML::Node s = item[shape];
    const std::string ws = w + " " + shape;
    bool from_to = false;
    if (shape == "box" || shape == "ellipsoid") {
      if (r.check_map(s, ws, {"size"}) && r.require(s, "size", ws)) {
        if (const auto sz = r.vec3(s["size"], ws + " size")) {
          if (sz->minCoeff() <= 0) r.error(s["size"], ws + ": size components must be > 0");
          v.size = *sz;
        }
      }
    } else if (shape == "sphere") {
      if (r.check_map(s, ws, {"radius"}) && r.require(s, "radius", ws)) v.radius = positive(r, s["radius"], ws + " radius");
    } else if (shape == "cylinder" || shape == "capsule" || shape == "cone" || shape == "helix") {
      if (r.check_map(s, ws, {"radius", "length", "from", "to"})) {
        if (r.require(s, "radius", ws)) v.radius = positive(r, s["radius"], ws + " radius");
        if (s["from"] || s["to"]) {
          from_to = true;
          if (s["length"]) r.error(s["length"], ws + ": give length or from/to, not both");
          const auto a = r.require(s, "from", ws) ? r.vec3(s["from"], ws + " from") : std::nullopt;
          const auto b = r.require(s, "to", ws) ? r.vec3(s["to"], ws + " to") : std::nullopt;
          if (a && b) {
            const Vec3 d = *b - *a;
            if (d.norm() < 1e-12) {
              r.error(s["to"], ws + ": from and to are the same point");
            } else {
              v.length = d.norm();
              v.position_local = 0.5 * (*a + *b);
              v.orientation_local = z_onto(d / d.norm());
            }
          }
        } else if (r.require(s, "length", ws)) {
          v.length = positive(r, s["length"], ws + " length");
        }
      }
    } else if (shape == "plane") {
      if (r.check_map(s, ws, {"size"}) && r.require(s, "size", ws)) {
        if (const auto sz = r.numbers(s["size"], ws + " size", 2, 2)) {
          if ((*sz)[0] <= 0 || (*sz)[1] <= 0) r.error(s["size"], ws + ": size components must be > 0");
          v.size = Vec3((*sz)[0], (*sz)[1], 0);
        }
      }
    } else if (shape == "mesh") {
      if (r.check_map(s, ws, {"file", "scale"}) && r.require(s, "file", ws)) {
        if (const auto f = r.string(s["file"], ws + " file")) {
          fs::path p(*f);
          if (p.is_relative()) p = fs::path(scene_dir) / p;
          p = p.lexically_normal();
          std::error_code ec;
          MeshData mesh;
          std::string problem;
          if (!fs::is_regular_file(p, ec))
            r.error(s["file"], ws + ": mesh file '" + *f + "' not found (looked for " + p.string() +
                                   "; relative paths are relative to the scene file's folder)");
          else if (!load_mesh(p, &mesh, &problem))   // what the renderer will load, checked now
            r.error(s["file"], ws + ": mesh file '" + *f + "': " + problem);
          v.mesh_file = p.string();
        }
        if (const YAML::Node sc = s["scale"]) {
          if (sc.IsSequence()) {
            if (const auto x = r.vec3(sc, ws + " scale")) v.scale = *x;
          } else if (const auto x = r.number(sc, ws + " scale")) {
            v.scale = Vec3::Constant(*x);
          }
          if (v.scale.minCoeff() <= 0) r.error(sc, ws + ": scale must be > 0");
        }
      }
    }
    if (item["position"] || item["orientation"]) {
      if (from_to) r.error(item, w + ": a shape given by from/to takes no position or orientation");
      if (item["position"]) v.position_local = r.vec3(item["position"], w + " position").value_or(Vec3::Zero());
      if (item["orientation"])
        v.orientation_local = read_orientation(r, item["orientation"], w + " orientation").value_or(Vec4(1, 0, 0, 0));
    }
    if (item["color"]) {
      if (const auto c = read_color(r, item["color"], w + " color")) {
        v.color = *c;
        v.has_color = true;
      }
    }
    out.push_back(v);
  }
  return out;
}

}  // namespace gimbal
