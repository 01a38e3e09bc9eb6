#pragma once
// Reads a run directory (docs/run_directory.md) into RunData: model.json, trajectory.csv,
// outputs.csv (optional) and summary.json (optional). Every error is a RenderError that names the
// file (and line, for CSV) and the problem. Render reads nothing else of the solver.
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/math/types.h"
#include "common/render_settings.h"
#include "render/csv_table.h"

namespace gimbal::render {

using Rgba = Eigen::Vector4d;  // 0..1

// One visual shape of a body, in body coordinates (docs/run_directory.md, "model.json").
struct VisualSpec {
  std::string shape;            // box sphere ellipsoid cylinder capsule cone plane helix line mesh
  Vec3 size = Vec3::Zero();     // box: full extents; ellipsoid: semi-axes; plane: size[0] x size[1]
  double radius = 0;            // sphere, cylinder, capsule, cone, helix, line
  double length = 0;            // cylinder, capsule (end to end), cone, helix, line (along local z)
  std::filesystem::path file;   // mesh: absolute path (resolved against the run directory)
  Vec3 scale = Vec3::Ones();    // mesh
  Vec3 position = Vec3::Zero();
  Vec4 orientation = Vec4(1, 0, 0, 0);
  Rgba color = Rgba(0.6, 0.6, 0.62, 1.0);
  bool has_color = false;
};

// The shapes model.json's visual[].shape may name (the contract test checks the solver's list).
const std::vector<std::string>& known_shapes();

struct BodySpec {
  std::string name;
  Vec3 equivalent_box = Vec3::Zero();
  std::map<std::string, Vec3> points;
  std::vector<VisualSpec> visuals;
};

struct JointSpec {
  std::string name, type, body1, body2;
  Vec3 point1 = Vec3::Zero(), point2 = Vec3::Zero();
  Vec3 axis1 = Vec3::UnitZ(), axis2 = Vec3::UnitZ();
};

// How a force element is drawn (model.json forces[].draw): a coil, a line, or not at all.
enum class ForceDraw { kNone, kHelix, kLine };
// The drawing of a force element whose model.json entry has no "draw" (run directories written
// before the force-kind table): by its type; nullopt for a type the renderer does not know.
std::optional<ForceDraw> force_draw_for_type(const std::string& type);
std::optional<ForceDraw> parse_force_draw(const std::string& draw);   // helix line none

struct ForceSpec {
  std::string name, type, body1, body2;   // body2 empty for one-body forces
  ForceDraw draw = ForceDraw::kNone;
  Vec3 point1 = Vec3::Zero(), point2 = Vec3::Zero();
  double radius = 0;                      // forces[].visual.radius: coil or line radius (0 = auto)
  double turns = 0;                       // forces[].visual.turns: coil turns (0 = auto)
  std::optional<Rgba> color;              // forces[].visual.color
};

// How the renderer draws a joint marker (show_joints), by joint type; nullopt for a type it does
// not know (drawn as a plain marker).
enum class JointMarker { kPoint, kAxis, kLine };
std::optional<JointMarker> joint_marker_for_type(const std::string& type);
// Joint types that keep point1 and point2 together (or at a fixed distance), so that body2's
// reach from body1 is bounded: the fixed-geometry ground placement uses them (ground.h).
bool joint_bounds_distance(const std::string& type);

// A flexible body: nodes in its frame's coordinates, line elements drawn as tubes, mode shapes.
struct FlexSpec {
  std::string name;
  std::string frame_body;                 // whose pose carries it ("" = ground)
  std::vector<Vec3> nodes;
  std::vector<std::pair<int, int>> elements;
  std::vector<std::vector<Vec3>> modes;   // modes[m][node]
  std::vector<std::vector<Vec3>> rotations;  // rotations[m][node]: the nodal rotation per mode (may be empty)
  double radius = 0;                      // tube radius (0 = auto)
  Rgba color = Rgba(0.85, 0.55, 0.2, 1.0);
};

// A road of model.json "roads" (docs/run_directory.md, "Roads"): its frame and its surface sampled
// on a rectilinear grid, which the renderer triangulates without knowing the road's formulas.
struct RoadObstacleSpec {
  std::string type;                       // bump pothole ramp step
  double from = 0, to = 0;                // ξ extent (to = +inf: a ramp or step that stays up)
  double lateral_min = -1e300, lateral_max = 1e300;   // η band
};
struct RoadSpec {
  std::string name;
  Vec3 origin = Vec3::Zero();
  Mat3 axes = Mat3::Identity();           // columns: ξ (along), η (across), ζ (up), global
  std::vector<double> xi, eta;            // the sample grid, increasing
  std::vector<double> height;             // height[i * eta.size() + j] at (xi[i], eta[j])
  std::vector<RoadObstacleSpec> obstacles;
  double h(size_t i, size_t j) const { return height[i * eta.size() + j]; }
  // origin + ξ_i axes[0] + η_j axes[1] + h axes[2]
  Vec3 point(size_t i, size_t j) const { return origin + axes.col(0) * xi[i] + axes.col(1) * eta[j] + axes.col(2) * h(i, j); }
};

// A trail of render.trails with its point resolved to body coordinates.
struct TrailSpec { int body = -1; Vec3 point = Vec3::Zero(); Rgba color = Rgba(0.8, 0.1, 0.1, 1); };

// A column of trajectory.csv or outputs.csv as model.json's "columns" describes it.
struct ColumnInfo { std::string unit, quantity; };

struct RunData {
  std::filesystem::path dir;
  std::string name = "run", description;
  Vec3 up = Vec3::UnitZ();
  double frame_rate = 30;
  std::vector<BodySpec> bodies;
  std::vector<VisualSpec> ground_visuals;
  std::vector<JointSpec> joints;
  std::vector<ForceSpec> forces;
  std::vector<FlexSpec> flexible;
  std::vector<RoadSpec> roads;            // model.json "roads" (empty for older runs)
  RenderSettings render;                  // common/render_settings.h, as the scene gave it
  std::vector<TrailSpec> trails;          // render.trails resolved
  std::map<std::string, ColumnInfo> columns;   // model.json "columns" (empty for older runs)
  Table trajectory;
  std::optional<Table> outputs;
  std::string status = "completed";       // summary.json "status": completed, failed, interrupted,
                                          // running (not finished: still running, or killed); unknown when absent
  std::string error;
  double stopped_at = 0;                  // failed_at or interrupted_at
  std::vector<std::string> warnings;      // incomplete last lines, outputs.csv shorter than the trajectory

  int frames() const { return trajectory.rows; }
  double time(int frame) const { return trajectory.at(frame, 0); }
  int body_index(const std::string& name) const;  // -1 when not found (or "ground")
};

// Reads RUN/: model.json and trajectory.csv are required, outputs.csv and summary.json optional.
// Checks that trajectory.csv has t and the 7 columns of every body (and q1.. of flexible bodies).
RunData read_run(const std::filesystem::path& dir);

// The pose of a body at one frame: position and rotation matrix (identity for ground or "").
struct Pose {
  Vec3 r = Vec3::Zero();
  Mat3 A = Mat3::Identity();
  Vec3 apply(const Vec3& local) const { return r + A * local; }
};

// Column indices of each body's 7 coordinates in the trajectory, computed once.
class PoseTable {
 public:
  explicit PoseTable(const RunData& run);
  Pose pose(int body, int frame) const;          // body < 0: ground
  Pose pose(const std::string& body, int frame) const;
  double modal(int flex, int mode, int frame) const;  // q_{mode+1} of flexible body flex

 private:
  const RunData* run_;
  std::vector<std::array<int, 7>> cols_;         // per body: columns of x y z e0 e1 e2 e3
  std::vector<std::vector<int>> modal_cols_;
};

}  // namespace gimbal::render
