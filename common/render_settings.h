#pragma once
// The scene's `render:` block, defined once for both stages (docs/scene_format.md, "Render"): the
// settings with their defaults, the keys each part of the block allows, the rules a value must
// meet, and the JSON form stored in model.json. solver/spec reads YAML into it (with file:line:col
// errors); solver/io writes it to model.json with to_json; render/ reads it back with
// render_settings_from_json. A new setting is one field here, one line in each of to_json and
// from_json, its key in the key list, and the code that draws it.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "common/math/types.h"

namespace gimbal {

// A camera of render.cameras: fixed (position, target), or following a body (follow, offset,
// target_offset). offset and target_offset are in global axes: eye = r_body + offset,
// target = r_body + target_offset.
struct CameraSetting {
  std::string follow;                     // body name; empty: a fixed camera
  Vec3 position = Vec3(0, -3, 1), target = Vec3::Zero();
  Vec3 offset = Vec3(-3, -3, 2), target_offset = Vec3::Zero();
  std::optional<Vec3> up;                 // default: the model's up (−gravity)
  double fov = 40;                        // vertical field of view, degrees, in (1, 170)
  bool replaces_preset = false;           // a camera named like a preset says so (else an error)
  std::optional<double> magnify;          // flexible-body deformation factor seen through it (> 0);
                                          // default render.magnify
  bool operator==(const CameraSetting& o) const;
};

// A trail: the path of a body point. The point is a named point of the body or body coordinates.
struct TrailSetting {
  std::string body;
  std::string point_name;                 // non-empty: a named point of the body
  Vec3 point = Vec3::Zero();              // body coordinates (point_name empty)
  std::optional<Vec4> color;              // RGBA 0..1; default dark red
  bool operator==(const TrailSetting& o) const;
};

struct PlotSetting {
  std::string name, x = "t", title;
  std::vector<std::string> y;
  bool operator==(const PlotSetting& o) const;
};

// The snapshot strip of `gimbal strip` and `gimbal run`.
struct StripSetting {
  int count = 5;                          // evenly spaced frames (times empty)
  std::vector<double> times;
  std::string view;                       // "" = the first of views
  int rows = 0, columns = 0;              // 0: one row up to 6 tiles, else about square
  std::string caption;
  bool operator==(const StripSetting& o) const;
};

// The background: a sky gradient, plain white, or one colour.
struct Background {
  enum Kind { kSky, kPlain, kColor } kind = kSky;
  Vec3 color = Vec3::Ones();              // kColor: RGB 0..1
  std::string text() const;               // "sky", "plain" or "#rrggbb"
  bool operator==(const Background& o) const { return kind == o.kind && (kind != kColor || color == o.color); }
};

enum class ShadowMode { kAuto, kOn, kOff };

struct RenderSettings {
  int width = 1280, height = 720;
  std::vector<std::string> views = {"iso"};   // each a preset or a camera; several: panels
  std::map<std::string, CameraSetting> cameras;
  double magnify = 1;                     // flexible-body deformation factor, > 0
  Background background;
  bool ground = true;
  ShadowMode shadows = ShadowMode::kAuto; // auto: on unless a frame has many triangles
  bool wireframe = false, show_joints = false, show_forces = false;
  std::optional<double> force_scale;      // arrow length per newton (m/N); default: auto
  std::vector<TrailSetting> trails;
  std::vector<PlotSetting> plots;
  StripSetting strip;
  bool operator==(const RenderSettings& o) const;
};

namespace render_keys {
// The keys each part of the block allows (check_map in the scene reader, and the contract test).
const std::vector<std::string>& block();
const std::vector<std::string>& fixed_camera();
const std::vector<std::string>& follow_camera();
const std::vector<std::string>& trail();
const std::vector<std::string>& plot();
const std::vector<std::string>& strip();
}  // namespace render_keys

// The rules a value must meet: each returns an error message, or "" when the value is good.
std::string check_render_size(double width, double height);
std::string check_fov(double fov);
std::string check_magnify(double magnify);
std::string check_force_scale(double scale);
std::string check_strip_count(double count);
std::string check_strip_grid(double rows, double columns);
// "sky", "plain" or "#rrggbb": the background, or nullopt.
std::optional<Background> parse_background(const std::string& text);
// A camera name that is a preset (or names one with "preset:") needs replaces_preset.
std::string check_camera_name(const std::string& name, bool replaces_preset);

// model.json's "render" object. to_json writes every field (defaults included).
nlohmann::json to_json(const RenderSettings& settings);

// Thrown by render_settings_from_json: `field` is the JSON path ("render.cameras.side.fov").
struct RenderSettingsError {
  std::string field, message;
};
// Reads model.json's "render" object; missing keys keep their defaults (older run directories).
RenderSettings render_settings_from_json(const nlohmann::json& j);

}  // namespace gimbal
