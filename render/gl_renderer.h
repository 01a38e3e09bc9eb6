#pragma once
// Draws FrameScenes with OpenGL 3.3 core (GLSL 330) into an app-owned 4x MSAA framebuffer,
// resolves it with glBlitFramebuffer and reads it back top-down. Lighting follows the camera: a key
// light (PCF shadow map) from above, behind the viewer and to the left, a fill from the right, a
// rim term at silhouettes, hemispheric ambient and a Blinn-Phong highlight. An endless ground
// plane with a grid fading into the horizon; a sky by view elevation, plain or one colour;
// optional wireframe; a transparent mode for ghosts.
#include <map>
#include <memory>
#include <vector>

#include "common/render_settings.h"
#include "render/camera.h"
#include "render/draw_list.h"
#include "render/gl_context.h"
#include "render/image.h"
#include "render/mesh_loader.h"

namespace gimbal::render {

struct Viewport { int x = 0, y = 0, width = 0, height = 0; };   // pixels, top-left origin

struct GroundSpec {
  bool enabled = true;
  Vec3 up = Vec3::UnitZ();
  double height = 0;              // of the plane along up
  double scale = 1;               // the scene's size: where the grid fades
  double spacing = 0.1;           // minor grid spacing (major lines every 5), lines through the origin
  Bounds envelope;                // what casts shadows: the shadow map covers it
};

struct ViewStyle {
  bool wireframe = false;
  bool shadows = true;
  bool transparent = false;       // clear to (0,0,0,0), no background or ground: premultiplied RGBA
  bool ground = true;
  bool bodies = true;             // false: background and ground only (the base of a ghost image)
  Background background;          // sky gradient, plain white or one colour
};

// A grid spacing of 1, 2 or 5 times a power of ten, about size / 8.
double nice_grid_spacing(double size);
// The ground of a scene, from its fixed geometry (SceneBuilder::ground(), ground.h).
GroundSpec ground_for(const SceneBuilder& scene);

// The lights of a view, from the camera (towards each light, unit).
struct Lights { Vec3 key, fill; };
Lights camera_lights(const Camera& camera, const Vec3& up);

class GlRenderer {
 public:
  // Creates the headless context (create_headless_context) on `backend` ("" = GIMBAL_GL).
  explicit GlRenderer(const std::string& backend = "");
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  void set_size(int width, int height);       // of the whole frame
  int width() const { return width_; }
  int height() const { return height_; }
  const GlContext& context() const { return *context_; }

  void upload(const MeshLibrary& meshes);     // meshes not uploaded yet
  void clear(const ViewStyle& style);         // the whole frame
  // Draws one view of a frame into a viewport (panels: several calls per frame).
  void draw(const FrameScene& scene, const Camera& camera, const Viewport& viewport, const GroundSpec& ground,
            const ViewStyle& style);
  // Resolves the MSAA buffer and reads the frame into `out` (3 = RGB, 4 = premultiplied RGBA),
  // rows top to bottom; out's buffer is reused when the size matches.
  void read(Image& out, int channels) { read(resolve(end_frame()), out, channels); }

  // The same in three steps, for frames in flight. llvmpipe finishes all queued work whenever a
  // resource that a queued scene renders to is sampled (the MSAA resolve) or mapped (ReadPixels),
  // so each step waits on a fence of its own and touches only finished resources:
  //   end_frame()     queues what clear/draw drew into the current slot (of 2), returns the slot;
  //                   the next clear/draw use the other slot;
  //   resolve(slot)   waits until that frame is rasterized, queues its resolve;
  //   read(slot, ..)  waits until the resolve is done and reads it back.
  // Frame k's resolve queued after frame k+1 is drawn, and its read after frame k+2 is drawn, keep
  // llvmpipe's threads busy while this thread builds and draws. A slot is drawn into again only
  // after its frame was resolved, and resolved into only after it was read (RenderError otherwise).
  int end_frame();
  int resolve(int slot);
  void read(int slot, Image& out, int channels);
  void discard(int slot) noexcept;            // drops a slot's frame, drawn or resolved, unread

 private:
  struct GpuMesh { unsigned vao = 0, vbo = 0, ebo = 0; int count = 0; bool closed = true; unsigned version = 0; };
  void upload_mesh(const TriMesh& mesh, GpuMesh& gm);
  void create_targets();
  void destroy_targets();
  void render_shadow_map(const FrameScene& scene, const Bounds& bounds, const Vec3& light_dir, const Vec3& up);
  void draw_bodies(const FrameScene& scene, const glm::mat4& view_proj, const Viewport& vp, const ViewStyle& style,
                   unsigned prog);
  void draw_ground(const Camera& camera, const GroundSpec& ground, const glm::vec3& horizon, unsigned prog);
  void draw_sky(const Camera& camera, double aspect, const GroundSpec& ground, const ViewStyle& style);
  unsigned trail_buffer(const std::vector<glm::vec3>* points);

  std::unique_ptr<GlContext> context_;
  int width_ = 0, height_ = 0, samples_ = 4;
  // Per slot: the MSAA target and the resolve target, each with the fence of its queued work
  // (null: nothing pending). marker_fbo_ (1x1) gives each fence a scene of its own, see end_frame().
  unsigned msaa_fbo_[2] = {}, msaa_color_[2] = {}, msaa_depth_[2] = {};
  unsigned resolve_fbo_[2] = {}, resolve_color_[2] = {};
  void* drawn_[2] = {};
  void* resolved_[2] = {};
  int slot_ = 0;                  // the slot clear() and draw() render into
  unsigned marker_fbo_ = 0, marker_color_ = 0;
  void* fence_after_marker();
  unsigned shadow_fbo_ = 0, shadow_tex_ = 0;
  unsigned mesh_prog_ = 0, mesh_plain_prog_ = 0, ground_plain_prog_ = 0, depth_prog_ = 0, ground_prog_ = 0, sky_prog_ = 0, line_prog_ = 0;
  unsigned quad_vao_ = 0, quad_vbo_ = 0, empty_vao_ = 0;
  std::vector<GpuMesh> meshes_;
  unsigned long library_serial_ = 0;
  std::map<const void*, std::pair<unsigned, unsigned>> trails_;   // points -> (vao, vbo)
  glm::mat4 light_vp_{1.0f};
  std::vector<uint8_t> readback_;
  std::vector<float> interleaved_;
};

}  // namespace gimbal::render
