#pragma once
// The run directory's format, shared by the stage that writes it (solver/io) and the one that
// reads it (render/): format tags, column names and the camera presets a scene may name
// (docs/run_directory.md). A change here is a change of the contract: bump the version tags.
#include <string>
#include <vector>

namespace gimbal::run_format {

inline constexpr const char* kModelFormat = "gimbal-model/1";      // model.json
inline constexpr const char* kSummaryFormat = "gimbal-summary/1";  // summary.json

// trajectory.csv: after t, the pose of each body as <body>.<suffix> in this order (CM position,
// Euler parameters), then each flexible body's modal coordinates <body>.q1 …, then extra states.
inline constexpr const char* kPoseSuffixes[7] = {"x", "y", "z", "e0", "e1", "e2", "e3"};
inline std::string pose_column(const std::string& body, int k) { return body + "." + kPoseSuffixes[k]; }
inline std::string modal_column(const std::string& body, int mode) {  // mode is 0-based
  return body + ".q" + std::to_string(mode + 1);
}

// outputs.csv column suffixes of a reaction (<joint>.fx …) and a velocity (<body>.vx …).
inline constexpr const char* kReactionSuffixes[6] = {"fx", "fy", "fz", "tx", "ty", "tz"};
inline constexpr const char* kVelocitySuffixes[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
inline constexpr const char* kEnergyColumns[3] = {"kinetic", "potential", "total"};
inline constexpr const char* kConstraintErrorColumn = "constraint_error";

// A column of trajectory.csv or outputs.csv as model.json's "columns" lists it: its unit ("" for a
// number without one, or not known: a measure's expression) and the quantity it measures.
struct Column {
  std::string name, unit, quantity;
};
inline constexpr const char* kPoseUnits[7] = {"m", "m", "m", "", "", "", ""};
inline constexpr const char* kReactionUnits[6] = {"N", "N", "N", "N m", "N m", "N m"};
inline constexpr const char* kVelocityUnits[6] = {"m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"};
inline constexpr const char* kEnergyUnit = "J";

// The renderer's camera presets, in the order the docs list them; "iso" is the default view.
// side/front/top are perspective, side-ortho/front-ortho/top-ortho the orthographic views of a
// paper figure. Presets and scene cameras are separate namespaces: a view name is a camera of
// render.cameras when there is one of that name, else a preset; "preset:side" is always the preset.
const std::vector<std::string>& view_presets();
inline constexpr const char* kDefaultView = "iso";
inline constexpr const char* kPresetPrefix = "preset:";
bool is_view_preset(const std::string& name);

}  // namespace gimbal::run_format
