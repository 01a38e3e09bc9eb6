#pragma once
// From one frame of a run to the list of things to draw (pure C++, no GL). A scene is a list of
// draw elements (draw_elements.h: bodies, force links, flexible bodies, joint markers, reaction
// arrows, trails); each fills its items for a frame and names the points that must be in view.
// A new kind of thing to draw is one more DrawElement. Built once per run (SceneBuilder), filled
// per frame into a reused FrameScene.
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "render/camera.h"
#include "render/ground.h"
#include "render/mesh_loader.h"
#include "render/run_reader.h"

namespace gimbal::render {

struct DrawItem {
  int mesh = 0;              // MeshLibrary id
  glm::mat4 model{1.0f};     // local -> world
  glm::vec4 color{1.0f};     // linear-ish RGBA, 0..1
  bool cull = true;          // back faces may be culled (closed mesh, no mirroring)
  bool framed = true;        // false: fixed ground geometry (a road) that views need not hold whole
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
  std::optional<double> force_scale;   // arrow length per newton (m/N); default: auto
};

// What every element can read: the run, its poses, the meshes and the scene's size.
struct SceneContext {
  const RunData* run = nullptr;
  MeshLibrary* meshes = nullptr;
  const PoseTable* poses = nullptr;
  SceneOptions options;
  double size = 1;           // diagonal of the bodies' motion bounds
};

using PointSink = std::function<void(const Vec3&)>;

class DrawElement {
 public:
  virtual ~DrawElement() = default;
  // Appends this element's items (and trails) for `frame`.
  virtual void build(int frame, FrameScene& out) const = 0;
  // Every point of this element's geometry at `frame` that a camera must keep in view (corners
  // of boxes that hold the geometry).
  virtual void frame_points(int frame, const PointSink& sink) const = 0;
};

class SceneBuilder {
 public:
  SceneBuilder(const RunData& run, MeshLibrary& meshes, const SceneOptions& options);
  ~SceneBuilder();
  SceneBuilder(const SceneBuilder&) = delete;   // the elements refer to its context
  SceneBuilder& operator=(const SceneBuilder&) = delete;

  // Fills `out` (its buffers are reused) with frame `frame` of the run.
  void build(int frame, FrameScene& out) const;

  const Bounds& motion_bounds() const { return framing_.bounds(); }  // everything drawn, all frames
  const FramingPoints& framing() const { return framing_; }          // what the presets frame
  const GroundPlacement& ground() const { return ground_; }          // from the model, not the motion
  // The bounds a camera's clip planes must hold: the motion and the ground's envelope.
  Bounds view_bounds() const;
  double scene_size() const { return context_.size; }
  double force_scale() const { return force_scale_; }                // m/N of the arrows; 0: none
  // The preset camera `name` for `aspect`, computed once (presets are fixed for the whole run; the
  // cache is not thread-safe: one SceneBuilder per rendering thread).
  Camera preset(const std::string& name, double aspect) const;
  const Vec3& up() const { return run_->up; }
  const RunData& run() const { return *run_; }
  const MeshLibrary& meshes() const { return *context_.meshes; }
  const PoseTable& poses() const { return poses_; }

 private:
  const RunData* run_;
  PoseTable poses_;
  SceneContext context_;
  std::vector<std::unique_ptr<DrawElement>> elements_;
  FramingPoints framing_;
  GroundPlacement ground_;
  double force_scale_ = 0;
  mutable std::vector<std::pair<std::pair<std::string, double>, Camera>> presets_;
};

// The colour of body i when its visual has none: a palette that stays distinct in greyscale.
glm::vec4 palette_color(int i);
glm::mat4 to_glm(const Vec3& r, const Mat3& A);

}  // namespace gimbal::render
