#pragma once
// From one frame of a run to the list of things to draw (pure C++, no GL): every body's visuals
// placed by its pose, springs as helices, strings as lines, flexible bodies deformed, joint markers,
// reaction-force arrows and trails. Built once per run (SceneBuilder), filled per frame into a
// reused FrameScene.
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "render/camera.h"
#include "render/mesh_loader.h"
#include "render/run_reader.h"

namespace gimbal::render {

struct DrawItem {
  int mesh = 0;              // MeshLibrary id
  glm::mat4 model{1.0f};     // local -> world
  glm::vec4 color{1.0f};     // linear-ish RGBA, 0..1
  bool cull = true;          // back faces may be culled (closed mesh, no mirroring)
};

struct TrailDraw {
  const std::vector<glm::vec3>* points = nullptr;  // the whole path, all frames
  int count = 0;                                    // points up to this frame
  glm::vec4 color{1.0f};
};

struct FrameScene {
  double time = 0;
  std::vector<DrawItem> items;
  std::vector<TrailDraw> trails;
  void clear() { items.clear(); trails.clear(); }
};

struct SceneOptions {
  double magnify = 1;        // flexible-body deformation factor (--magnify, render.magnify)
  bool show_joints = false;
  bool show_forces = false;
  bool trails = true;
};

class SceneBuilder {
 public:
  SceneBuilder(const RunData& run, MeshLibrary& meshes, const SceneOptions& options);

  // Fills `out` (its buffers are reused) with frame `frame` of the run.
  void build(int frame, FrameScene& out) const;

  const Bounds& motion_bounds() const { return bounds_; }  // of the drawn geometry over all frames
  double ground_height() const { return ground_height_; }  // along "up": just under the lowest point
  double scene_size() const { return size_; }
  const Vec3& up() const { return run_->up; }
  const RunData& run() const { return *run_; }
  const MeshLibrary& meshes() const { return *meshes_; }
  const PoseTable& poses() const { return poses_; }

 private:
  struct Part { int mesh; glm::mat4 local; glm::vec4 color; bool cull; };
  struct Spring { int body1, body2; Vec3 p1, p2; float radius, turns; bool line; glm::vec4 color; int mesh; };
  struct Arrow { int body2; Vec3 p2; int col; };   // col: index of <joint>.fx in outputs
  struct Trail { std::vector<glm::vec3> points; glm::vec4 color; };

  void add_parts(const std::vector<VisualSpec>& visuals, std::vector<Part>& out, const glm::vec4& fallback);
  Vec3 flex_node(int f, int node, int frame) const;
  void add_segment(const Vec3& a, const Vec3& b, float radius, int mesh, const glm::vec4& color,
                   std::vector<DrawItem>& out) const;

  const RunData* run_;
  MeshLibrary* meshes_;
  SceneOptions options_;
  PoseTable poses_;
  std::vector<std::vector<Part>> body_parts_;
  std::vector<Part> ground_parts_;
  std::vector<Spring> springs_;
  std::vector<Arrow> arrows_;
  std::vector<Trail> trails_;
  Bounds bounds_;
  double ground_height_ = 0, size_ = 1, arrow_scale_ = 0, marker_ = 0.01;
};

// The colour of body i when its visual has none: a palette that stays distinct in greyscale.
glm::vec4 palette_color(int i);
glm::mat4 to_glm(const Vec3& r, const Mat3& A);

}  // namespace gimbal::render
