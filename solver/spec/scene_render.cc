// The scene's render: block read into RenderSettings (common/render_settings.h, the one definition
// of the settings, their keys and rules; docs/scene_format.md, "Render"). This file only maps YAML
// nodes to fields and reports problems at the node's file:line:col.
#include <cmath>

#include "common/limits.h"
#include "common/render_settings.h"
#include "common/run_format.h"
#include "solver/spec/scene_parts.h"

namespace gimbal {

namespace {

// Reports `problem` (a rule's message from render_settings.h) at n; true when there is none.
bool ok(SceneReader& r, const YAML::Node& n, const std::string& what, const std::string& problem) {
  if (problem.empty()) return true;
  r.error(n, what + ": " + problem);
  return false;
}

bool check_body(SceneReader& r, const YAML::Node& n, const std::string& what,
                const std::vector<std::string>& bodies, std::string* out) {
  const auto s = r.string(n, what);
  if (!s) return false;
  for (const auto& b : bodies)
    if (b == *s) { *out = *s; return true; }
  r.error(n, what + ": unknown body '" + *s + "'" + did_you_mean(*s, bodies));
  return false;
}

std::optional<std::vector<std::string>> string_list(SceneReader& r, const YAML::Node& n, const std::string& what) {
  if (n.IsScalar()) return std::vector<std::string>{n.Scalar()};
  if (!n.IsSequence()) {
    r.error(n, what + ": expected a list of names");
    return std::nullopt;
  }
  std::vector<std::string> out;
  for (size_t k = 0; k < n.size(); ++k)
    if (const auto s = r.string(n[k], what)) out.push_back(*s);
  return out;
}

std::optional<CameraSetting> read_camera(SceneReader& r, const YAML::Node& n, const std::string& name,
                                         const std::vector<std::string>& bodies) {
  const std::string what = "render camera '" + name + "'";
  CameraSetting cam;
  const bool follow = n.IsMap() && n["follow"];
  if (!r.check_map(n, what, follow ? render_keys::follow_camera() : render_keys::fixed_camera())) return std::nullopt;
  if (follow) {
    check_body(r, n["follow"], what + " follow", bodies, &cam.follow);
    if (cam.follow.empty()) cam.follow = "?";   // reported; keep it a follow camera
    if (n["offset"]) cam.offset = r.vec3(n["offset"], what + " offset").value_or(cam.offset);
    if (n["target_offset"]) cam.target_offset = r.vec3(n["target_offset"], what + " target_offset").value_or(Vec3::Zero());
  } else {
    if (r.require(n, "position", what)) cam.position = r.vec3(n["position"], what + " position").value_or(cam.position);
    if (n["target"]) cam.target = r.vec3(n["target"], what + " target").value_or(Vec3::Zero());
  }
  if (n["up"]) {
    const auto up = r.vec3(n["up"], what + " up");
    if (up && up->norm() < 1e-12) r.error(n["up"], what + ": up has zero length");
    else if (up) cam.up = *up;
  }
  if (n["fov"])
    if (const auto f = r.number(n["fov"], what + " fov"); f && ok(r, n["fov"], what, check_fov(*f))) cam.fov = *f;
  if (n["replaces_preset"]) cam.replaces_preset = r.boolean(n["replaces_preset"], what + " replaces_preset").value_or(false);
  if (n["magnify"])
    if (const auto m = r.number(n["magnify"], what + " magnify"); m && ok(r, n["magnify"], what, check_magnify(*m)))
      cam.magnify = *m;
  return cam;
}

void read_cameras(SceneReader& r, const YAML::Node& c, const std::vector<std::string>& bodies, RenderSettings& out) {
  if (!c.IsMap()) {
    r.error(c, "render cameras: expected a map of name: {position, target, up, fov} or {follow, offset}");
    return;
  }
  for (auto it = c.begin(); it != c.end(); ++it) {
    const std::string name = it->first.Scalar();
    const auto cam = read_camera(r, it->second, name, bodies);
    if (!cam) continue;
    if (ok(r, it->first, "render camera '" + name + "'", check_camera_name(name, cam->replaces_preset)))
      out.cameras[name] = *cam;
  }
}

void read_views(SceneReader& r, const YAML::Node& vs, RenderSettings& out) {
  const auto v = string_list(r, vs, "render views");
  if (!v) return;
  if (v->empty()) {
    r.error(vs, "render views: give at least one view");
    return;
  }
  out.views = *v;
  std::vector<std::string> known = run_format::view_presets();
  std::string presets;
  for (const auto& p : known) presets += (presets.empty() ? "" : ", ") + p;
  for (const auto& c : out.cameras) known.push_back(c.first);
  for (size_t k = 0; k < v->size(); ++k) {
    const std::string& name = (*v)[k];
    const std::string bare = name.rfind(run_format::kPresetPrefix, 0) == 0 ? name.substr(std::char_traits<char>::length(run_format::kPresetPrefix)) : name;
    bool found = out.cameras.count(name) > 0 || run_format::is_view_preset(bare);
    if (!found)
      r.error(vs.IsSequence() ? vs[k] : vs, "render views: '" + name + "' is neither a camera of render.cameras nor a preset (" +
                                                presets + ")" + did_you_mean(name, known));
  }
}

std::optional<TrailSetting> read_trail(SceneReader& r, const YAML::Node& t, const std::string& w,
                                       const std::vector<std::string>& bodies) {
  if (!r.check_map(t, w, render_keys::trail()) || !r.require(t, "body", w)) return std::nullopt;
  TrailSetting trail;
  check_body(r, t["body"], w + " body", bodies, &trail.body);
  if (const YAML::Node p = t["point"]) {
    if (p.IsScalar()) trail.point_name = p.Scalar();   // a named point of the body
    else if (const auto v = r.vec3(p, w + " point")) trail.point = *v;
  }
  if (t["color"])
    if (const auto c = read_color(r, t["color"], w + " color")) trail.color = *c;
  return trail;
}

template <class Item, class ReadItem>
void read_list(SceneReader& r, const YAML::Node& n, const std::string& what, const std::string& expected,
               std::vector<Item>& out, ReadItem read_item) {
  if (!n.IsSequence()) {
    r.error(n, what + ": expected a list of " + expected);
    return;
  }
  for (size_t k = 0; k < n.size(); ++k)
    if (auto item = read_item(n[k], k)) out.push_back(*item);
}

std::optional<PlotSetting> read_plot(SceneReader& r, const YAML::Node& p, size_t k) {
  const std::string w = "render plot " + std::to_string(k + 1);
  if (!r.check_map(p, w, render_keys::plot())) return std::nullopt;
  PlotSetting plot;
  plot.name = "plot" + std::to_string(k + 1);
  if (p["name"]) plot.name = r.string(p["name"], w + " name").value_or(plot.name);
  if (r.require(p, "y", w))
    if (const auto ys = string_list(r, p["y"], w + " y")) plot.y = *ys;
  if (p["x"]) plot.x = r.string(p["x"], w + " x").value_or("t");
  if (p["title"]) plot.title = r.string(p["title"], w + " title").value_or("");
  return plot;
}

void read_strip(SceneReader& r, const YAML::Node& s, RenderSettings& out) {
  if (!r.check_map(s, "render strip", render_keys::strip())) return;
  StripSetting& strip = out.strip;
  if (s["count"])
    if (const auto c = r.number(s["count"], "render strip count"); c && ok(r, s["count"], "render strip", check_strip_count(*c)))
      strip.count = static_cast<int>(*c);
  if (s["times"])
    if (const auto t = r.numbers(s["times"], "render strip times", 1, limits::kMaxStripSnapshots)) strip.times = *t;
  if (s["count"] && s["times"]) r.error(s, "render strip: give count or times, not both");
  if (s["view"]) strip.view = r.string(s["view"], "render strip view").value_or("");
  if (s["grid"])
    if (const auto g = r.numbers(s["grid"], "render strip grid [rows, columns]", 2, 2);
        g && ok(r, s["grid"], "render strip", check_strip_grid((*g)[0], (*g)[1]))) {
      strip.rows = static_cast<int>((*g)[0]);
      strip.columns = static_cast<int>((*g)[1]);
    }
  if (s["caption"]) strip.caption = r.string(s["caption"], "render strip caption").value_or("");
}

}  // namespace

RenderSettings read_render(SceneReader& r, const YAML::Node& n, const std::vector<std::string>& bodies) {
  RenderSettings out;
  if (!n || n.IsNull()) return out;
  if (!r.check_map(n, "render", render_keys::block())) return out;
  if (n["size"])
    if (const auto s = r.numbers(n["size"], "render size [width, height]", 2, 2);
        s && ok(r, n["size"], "render", check_render_size((*s)[0], (*s)[1]))) {
      out.width = static_cast<int>((*s)[0]);
      out.height = static_cast<int>((*s)[1]);
    }
  if (n["cameras"]) read_cameras(r, n["cameras"], bodies, out);
  if (n["views"]) read_views(r, n["views"], out);
  if (n["magnify"])
    if (const auto m = r.number(n["magnify"], "render magnify"); m && ok(r, n["magnify"], "render", check_magnify(*m)))
      out.magnify = *m;
  if (const YAML::Node b = n["background"]) {
    const auto bg = b.IsScalar() ? parse_background(b.Scalar()) : std::nullopt;
    if (bg) out.background = *bg;
    else r.error(b, "render background: expected sky, plain or a colour \"#rrggbb\"");
  }
  for (const auto& [key, field] : {std::pair<const char*, bool*>{"ground", &out.ground}, {"wireframe", &out.wireframe},
                                   {"show_joints", &out.show_joints}, {"show_forces", &out.show_forces}})
    if (n[key]) *field = r.boolean(n[key], std::string("render ") + key).value_or(*field);
  if (const YAML::Node s = n["shadows"]) {
    if (s.IsScalar() && s.Scalar() == "auto") out.shadows = ShadowMode::kAuto;
    else if (const auto b = r.boolean(s, "render shadows (true, false or auto)")) out.shadows = *b ? ShadowMode::kOn : ShadowMode::kOff;
  }
  if (n["force_scale"])
    if (const auto f = r.number(n["force_scale"], "render force_scale");
        f && ok(r, n["force_scale"], "render", check_force_scale(*f)))
      out.force_scale = *f;
  if (n["trails"])
    read_list(r, n["trails"], "render trails", "{body, point, color}", out.trails, [&](const YAML::Node& t, size_t k) {
      return read_trail(r, t, "render trail " + std::to_string(k + 1), bodies);
    });
  if (n["plots"])
    read_list(r, n["plots"], "render plots", "{name, y: [columns], x, title}", out.plots,
              [&](const YAML::Node& p, size_t k) { return read_plot(r, p, k); });
  if (n["strip"]) read_strip(r, n["strip"], out);
  return out;
}

}  // namespace gimbal
