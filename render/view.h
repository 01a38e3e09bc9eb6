#pragma once
// One image of one frame: a view made of one or more camera panels side by side ("side+front"),
// with the time stamp and scene name drawn over it. Used by render, strip, ghost and the tests.
#include <optional>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/draw_list.h"
#include "render/gl_renderer.h"
#include "render/image.h"

namespace gimbal::render {

// "side+front" -> {"side", "front"}; InputError for an empty name.
std::vector<std::string> split_view(const std::string& view);

// The camera `name` at `frame`: a camera of render.cameras when there is one of that name, else a
// preset (side, front, top, iso, side-ortho, front-ortho, top-ortho); "preset:NAME" is always the
// preset. InputError naming the known views (with "did you mean") when it is neither.
Camera resolve_camera(const std::string& name, const SceneBuilder& scene, int frame, double aspect);
// The flexible-body deformation factor of a view: `command_line` when given, else the `magnify`
// of the first of its panels' cameras that sets one, else render.magnify.
double view_magnify(const RunData& run, const std::string& view, std::optional<double> command_line);
// The names a view may take in this run.
std::vector<std::string> known_views(const RunData& run);

struct FrameStyle {
  bool overlay = true;            // time stamp, scene name, panel names
  bool transparent = false;       // premultiplied RGBA with a transparent background (ghosts)
  bool bodies = true;             // false: background and ground only
  bool wireframe = false;
  bool shadows = true;
  bool ground = true;
  Background background;          // render.background: sky, plain or a colour
  std::string caption;            // extra text after the time stamp (e.g. "x50 deformation")
  int camera_frame = -1;          // >= 0: cameras placed as at this frame (a ghost: one camera)
};

class FrameRenderer {
 public:
  FrameRenderer(GlRenderer& gl, const SceneBuilder& scene);
  ~FrameRenderer();   // frames submitted and not collected are dropped
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // Renders `frame` of the panels at width x height into `out` (3 channels, or 4 when transparent).
  // Panel cameras are framed for the panel's aspect. Buffers are reused from call to call.
  void render(int frame, const std::vector<std::string>& panels, int width, int height, const FrameStyle& style,
              Image& out);

  // render() in two halves, for frames in flight: submit() draws a frame and queues it (and the
  // resolve of the frame before), collect() reads back and overlays the oldest submitted frame.
  // Up to kInFlight frames submitted and not collected; `panels` and `style` must stay alive until
  // their frame is collected. The pixels are those of render().
  static constexpr int kInFlight = 3;
  void submit(int frame, const std::vector<std::string>& panels, int width, int height, const FrameStyle& style);
  void collect(Image& out);
  int in_flight() const { return pending_count_; }

  const SceneBuilder& scene() const { return *scene_; }

 private:
  GlRenderer* gl_;
  const SceneBuilder* scene_;
  struct Pending {
    int slot = 0;                 // GlRenderer's
    bool resolved = false;
    double time = 0;
    const std::vector<std::string>* panels = nullptr;
    const FrameStyle* style = nullptr;
    std::vector<Viewport> viewports;
    std::vector<Camera> cameras;
  };
  GroundSpec ground_;
  FrameScene frame_scene_;
  Pending pending_[kInFlight];
  int pending_first_ = 0, pending_count_ = 0;
};

// Triangles drawn per frame above which render.shadows "auto" turns shadows off (the shadow pass
// costs about as much as the main pass on llvmpipe).
constexpr long kAutoShadowTriangles = 60000;
// Whether a scene gets shadows under its render settings.
bool shadows_for(const SceneBuilder& scene);
// The style of `gimbal render` and `gimbal strip` from the run's settings: render.wireframe,
// shadows (shadows_for), ground, background, and the "deformation xK" caption of a flexible run
// drawn at magnify K != 1.
FrameStyle run_style(const SceneBuilder& scene, double magnify);

// The overlay text: "t = 1.250 s".
std::string time_label(double t);

}  // namespace gimbal::render
