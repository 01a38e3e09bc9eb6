#include "common/render_settings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "common/limits.h"
#include "common/run_format.h"

namespace gimbal {
namespace {

using json = nlohmann::json;

json vec_json(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

// Typed reads of one JSON object; errors name the field's path.
struct Fields {
  const json& j;
  std::string path;

  [[noreturn]] void bad(const std::string& key, const std::string& what) const {
    throw RenderSettingsError{path + "." + key, what};
  }
  bool has(const char* key) const { return j.contains(key) && !j[key].is_null(); }
  double number(const char* key) const {
    const json& v = j[key];
    if (!v.is_number()) bad(key, std::string("expected a number, found ") + v.type_name());
    const double x = v.get<double>();
    if (!std::isfinite(x)) bad(key, "not a finite number");
    return x;
  }
  bool boolean(const char* key) const {
    if (!j[key].is_boolean()) bad(key, "expected true or false");
    return j[key].get<bool>();
  }
  std::string string(const char* key) const {
    if (!j[key].is_string()) bad(key, "expected a string");
    return j[key].get<std::string>();
  }
  Vec3 vec3(const char* key) const {
    const json& v = j[key];
    if (!v.is_array() || v.size() != 3) bad(key, "expected an array of 3 numbers");
    Vec3 out;
    for (int k = 0; k < 3; ++k) {
      if (!v[k].is_number() || !std::isfinite(v[k].get<double>())) bad(key, "expected an array of 3 numbers");
      out[k] = v[k].get<double>();
    }
    return out;
  }
  Vec4 color(const char* key) const {
    const json& v = j[key];
    if (!v.is_array() || (v.size() != 3 && v.size() != 4)) bad(key, "expected [r, g, b(, a)] in 0..1");
    Vec4 c(0, 0, 0, 1);
    for (size_t k = 0; k < v.size(); ++k) {
      if (!v[k].is_number() || v[k].get<double>() < 0 || v[k].get<double>() > 1) bad(key, "expected [r, g, b(, a)] in 0..1");
      c[int(k)] = v[k].get<double>();
    }
    return c;
  }
  std::vector<std::string> strings(const char* key) const {
    std::vector<std::string> out;
    const json& v = j[key];
    if (v.is_string()) return {v.get<std::string>()};
    if (!v.is_array()) bad(key, "expected a list of names");
    for (const auto& e : v) {
      if (!e.is_string()) bad(key, "expected a list of names");
      out.push_back(e.get<std::string>());
    }
    return out;
  }
  void check(const char* key, const std::string& problem) const {
    if (!problem.empty()) bad(key, problem);
  }
};

CameraSetting camera_from_json(const Fields& f) {
  CameraSetting c;
  if (f.has("follow")) {
    c.follow = f.string("follow");
    if (f.has("offset")) c.offset = f.vec3("offset");
    if (f.has("target_offset")) c.target_offset = f.vec3("target_offset");
  } else {
    if (f.has("position")) c.position = f.vec3("position");
    if (f.has("target")) c.target = f.vec3("target");
  }
  if (f.has("up")) {
    c.up = f.vec3("up");
    if (c.up->norm() < 1e-12) f.bad("up", "zero length");
  }
  if (f.has("fov")) c.fov = f.number("fov");
  f.check("fov", check_fov(c.fov));
  if (f.has("replaces_preset")) c.replaces_preset = f.boolean("replaces_preset");
  if (f.has("magnify")) {
    c.magnify = f.number("magnify");
    f.check("magnify", check_magnify(*c.magnify));
  }
  return c;
}

json camera_json(const CameraSetting& c) {
  json out = json::object();
  if (!c.follow.empty()) {
    out["follow"] = c.follow;
    out["offset"] = vec_json(c.offset);
    out["target_offset"] = vec_json(c.target_offset);
  } else {
    out["position"] = vec_json(c.position);
    out["target"] = vec_json(c.target);
  }
  if (c.up) out["up"] = vec_json(*c.up);
  out["fov"] = c.fov;
  if (c.replaces_preset) out["replaces_preset"] = true;
  if (c.magnify) out["magnify"] = *c.magnify;
  return out;
}

std::vector<TrailSetting> trails_from_json(const json& j, const Fields& f) {
  std::vector<TrailSetting> out;
  if (!j.is_array()) f.bad("trails", "expected a list");
  for (size_t i = 0; i < j.size(); ++i) {
    const Fields t{j[i], "render.trails[" + std::to_string(i) + "]"};
    if (!t.j.is_object()) f.bad("trails", "expected a list of {body, point, color}");
    TrailSetting ts;
    ts.body = t.string("body");
    if (t.has("point")) {
      if (t.j["point"].is_string()) ts.point_name = t.string("point");
      else ts.point = t.vec3("point");
    }
    if (t.has("color")) ts.color = t.color("color");
    out.push_back(ts);
  }
  return out;
}

std::vector<PlotSetting> plots_from_json(const json& j, const Fields& f) {
  std::vector<PlotSetting> out;
  if (!j.is_array()) f.bad("plots", "expected a list");
  for (size_t i = 0; i < j.size(); ++i) {
    const Fields p{j[i], "render.plots[" + std::to_string(i) + "]"};
    if (!p.j.is_object()) f.bad("plots", "expected a list of {name, y, x, title}");
    PlotSetting ps;
    ps.name = p.has("name") ? p.string("name") : "plot" + std::to_string(i + 1);
    if (p.has("x")) ps.x = p.string("x");
    if (p.has("title")) ps.title = p.string("title");
    if (p.has("y")) ps.y = p.strings("y");
    if (ps.y.empty()) p.bad("y", "expected one or more column names");
    out.push_back(ps);
  }
  return out;
}

StripSetting strip_from_json(const json& j, const Fields& f) {
  StripSetting out;
  const Fields st{j, "render.strip"};
  if (!st.j.is_object()) f.bad("strip", "expected an object");
  if (st.has("count")) {
    const double c = st.number("count");
    st.check("count", check_strip_count(c));
    out.count = int(c);
  }
  if (st.has("times")) {
    if (!st.j["times"].is_array()) st.bad("times", "expected a list of times");
    for (const auto& t : st.j["times"]) {
      if (!t.is_number()) st.bad("times", "expected a list of times");
      out.times.push_back(t.get<double>());
    }
  }
  if (st.has("view")) out.view = st.string("view");
  if (st.has("grid")) {
    const json& g = st.j["grid"];
    if (!g.is_array() || g.size() != 2 || !g[0].is_number() || !g[1].is_number()) st.bad("grid", "expected [rows, columns]");
    st.check("grid", check_strip_grid(g[0].get<double>(), g[1].get<double>()));
    out.rows = g[0].get<int>();
    out.columns = g[1].get<int>();
  }
  if (st.has("caption")) out.caption = st.string("caption");
  return out;
}

}  // namespace

bool CameraSetting::operator==(const CameraSetting& o) const {
  if (follow != o.follow || up != o.up || fov != o.fov || replaces_preset != o.replaces_preset || magnify != o.magnify)
    return false;
  return follow.empty() ? position == o.position && target == o.target
                        : offset == o.offset && target_offset == o.target_offset;
}
bool TrailSetting::operator==(const TrailSetting& o) const {
  return body == o.body && point_name == o.point_name && (!point_name.empty() || point == o.point) && color == o.color;
}
bool PlotSetting::operator==(const PlotSetting& o) const {
  return name == o.name && x == o.x && title == o.title && y == o.y;
}
bool StripSetting::operator==(const StripSetting& o) const {
  return count == o.count && times == o.times && view == o.view && rows == o.rows && columns == o.columns &&
         caption == o.caption;
}
bool RenderSettings::operator==(const RenderSettings& o) const {
  return width == o.width && height == o.height && views == o.views && cameras == o.cameras && magnify == o.magnify &&
         background == o.background && ground == o.ground && shadows == o.shadows && wireframe == o.wireframe &&
         show_joints == o.show_joints && show_forces == o.show_forces && force_scale == o.force_scale &&
         trails == o.trails && plots == o.plots && strip == o.strip;
}

std::string Background::text() const {
  if (kind == kSky) return "sky";
  if (kind == kPlain) return "plain";
  char buf[16];
  auto byte = [](double c) { return int(std::lround(std::clamp(c, 0.0, 1.0) * 255)); };
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(color.x()), byte(color.y()), byte(color.z()));
  return buf;
}

namespace render_keys {
const std::vector<std::string>& block() {
  static const std::vector<std::string> k = {"size",   "views",       "cameras",     "magnify",     "background",
                                             "ground", "shadows",     "wireframe",   "show_joints", "show_forces",
                                             "force_scale", "trails", "plots",       "strip"};
  return k;
}
const std::vector<std::string>& fixed_camera() {
  static const std::vector<std::string> k = {"position", "target", "up", "fov", "replaces_preset", "magnify"};
  return k;
}
const std::vector<std::string>& follow_camera() {
  static const std::vector<std::string> k = {"follow", "offset", "target_offset", "up", "fov", "replaces_preset", "magnify"};
  return k;
}
const std::vector<std::string>& trail() {
  static const std::vector<std::string> k = {"body", "point", "color"};
  return k;
}
const std::vector<std::string>& plot() {
  static const std::vector<std::string> k = {"name", "y", "x", "title"};
  return k;
}
const std::vector<std::string>& strip() {
  static const std::vector<std::string> k = {"count", "times", "view", "grid", "caption"};
  return k;
}
}  // namespace render_keys

std::string check_render_size(double w, double h) {
  if (w < 8 || h < 8 || w != std::floor(w) || h != std::floor(h) || w > 8192 || h > 8192)
    return "size must be two whole numbers of pixels in 8..8192";
  return "";
}
std::string check_fov(double fov) {
  return fov > 1 && fov < 170 ? "" : "fov is the vertical field of view in degrees, in (1, 170)";
}
std::string check_magnify(double m) { return m > 0 && std::isfinite(m) ? "" : "magnify must be > 0"; }
std::string check_force_scale(double s) {
  return s > 0 && std::isfinite(s) ? "" : "force_scale is the arrow length per newton (m/N), > 0";
}
std::string check_strip_count(double c) {
  return c >= 1 && c == std::floor(c) && c <= limits::kMaxStripSnapshots
             ? ""
             : "count must be a whole number in 1.." + std::to_string(limits::kMaxStripSnapshots);
}
std::string check_strip_grid(double r, double c) {
  if (r < 1 || c < 1 || r != std::floor(r) || c != std::floor(c) || r * c > limits::kMaxStripSnapshots)
    return "grid is [rows, columns], whole numbers >= 1, at most 1000 tiles";
  return "";
}

std::optional<Background> parse_background(const std::string& s) {
  Background b;
  if (s == "sky") return b;
  if (s == "plain") {
    b.kind = Background::kPlain;
    return b;
  }
  if (s.size() != 7 || s[0] != '#' || s.find_first_not_of("0123456789abcdefABCDEF", 1) != std::string::npos)
    return std::nullopt;
  b.kind = Background::kColor;
  for (int k = 0; k < 3; ++k) b.color[k] = std::stoi(s.substr(1 + 2 * k, 2), nullptr, 16) / 255.0;
  return b;
}

std::string check_camera_name(const std::string& name, bool replaces_preset) {
  if (name.rfind(run_format::kPresetPrefix, 0) == 0)
    return "a camera name may not start with \"" + std::string(run_format::kPresetPrefix) + "\"";
  if (run_format::is_view_preset(name) && !replaces_preset)
    return "'" + name + "' is the name of a preset view; rename the camera, or say `replaces_preset: true` "
           "(the preset stays reachable as " + run_format::kPresetPrefix + name + ")";
  return "";
}

json to_json(const RenderSettings& s) {
  json out = json::object();
  out["size"] = json::array({s.width, s.height});
  out["views"] = s.views;
  out["cameras"] = json::object();
  for (const auto& [name, c] : s.cameras) out["cameras"][name] = camera_json(c);
  out["magnify"] = s.magnify;
  out["background"] = s.background.text();
  out["ground"] = s.ground;
  out["shadows"] = s.shadows == ShadowMode::kAuto ? json("auto") : json(s.shadows == ShadowMode::kOn);
  out["wireframe"] = s.wireframe;
  out["show_joints"] = s.show_joints;
  out["show_forces"] = s.show_forces;
  if (s.force_scale) out["force_scale"] = *s.force_scale;
  out["trails"] = json::array();
  for (const auto& t : s.trails) {
    json jt = {{"body", t.body}};
    jt["point"] = t.point_name.empty() ? vec_json(t.point) : json(t.point_name);
    if (t.color) jt["color"] = json::array({(*t.color)[0], (*t.color)[1], (*t.color)[2], (*t.color)[3]});
    out["trails"].push_back(jt);
  }
  out["plots"] = json::array();
  for (const auto& p : s.plots) {
    json jp = {{"name", p.name}, {"y", p.y}, {"x", p.x}};
    if (!p.title.empty()) jp["title"] = p.title;
    out["plots"].push_back(jp);
  }
  json strip = {{"count", s.strip.count}, {"view", s.strip.view}};
  if (!s.strip.times.empty()) strip["times"] = s.strip.times;
  if (s.strip.rows > 0) strip["grid"] = json::array({s.strip.rows, s.strip.columns});
  if (!s.strip.caption.empty()) strip["caption"] = s.strip.caption;
  out["strip"] = strip;
  return out;
}

RenderSettings render_settings_from_json(const json& j) {
  RenderSettings s;
  if (!j.is_object()) throw RenderSettingsError{"render", "expected an object"};
  const Fields f{j, "render"};
  if (f.has("size")) {
    const json& z = j["size"];
    if (!z.is_array() || z.size() != 2 || !z[0].is_number() || !z[1].is_number()) f.bad("size", "expected [width, height]");
    f.check("size", check_render_size(z[0].get<double>(), z[1].get<double>()));
    s.width = z[0].get<int>();
    s.height = z[1].get<int>();
  }
  if (f.has("views")) {
    s.views = f.strings("views");
    if (s.views.empty()) f.bad("views", "give at least one view");
  }
  if (f.has("cameras")) {
    if (!j["cameras"].is_object()) f.bad("cameras", "expected an object of cameras");
    for (const auto& [name, c] : j["cameras"].items()) {
      if (!c.is_object()) f.bad("cameras." + name, "expected an object");
      s.cameras[name] = camera_from_json(Fields{c, "render.cameras." + name});
    }
  }
  if (f.has("magnify")) s.magnify = f.number("magnify");
  f.check("magnify", check_magnify(s.magnify));
  if (f.has("background")) {
    const auto b = parse_background(f.string("background"));
    if (!b) f.bad("background", "expected sky, plain or \"#rrggbb\"");
    s.background = *b;
  }
  if (f.has("ground")) s.ground = f.boolean("ground");
  if (f.has("shadows")) {
    if (j["shadows"].is_boolean()) s.shadows = j["shadows"].get<bool>() ? ShadowMode::kOn : ShadowMode::kOff;
    else if (j["shadows"] != "auto") f.bad("shadows", "expected true, false or \"auto\"");
  }
  if (f.has("wireframe")) s.wireframe = f.boolean("wireframe");
  if (f.has("show_joints")) s.show_joints = f.boolean("show_joints");
  if (f.has("show_forces")) s.show_forces = f.boolean("show_forces");
  if (f.has("force_scale")) {
    s.force_scale = f.number("force_scale");
    f.check("force_scale", check_force_scale(*s.force_scale));
  }
  if (f.has("trails")) s.trails = trails_from_json(j["trails"], f);
  if (f.has("plots")) s.plots = plots_from_json(j["plots"], f);
  if (f.has("strip")) s.strip = strip_from_json(j["strip"], f);
  return s;
}

}  // namespace gimbal
