#pragma once
// A headless OpenGL 3.3+ core context. The renderer never draws to the context's own framebuffer
// (it renders into its own FBOs), so a backend only has to make a context current: OSMesa now,
// EGL surfaceless later (docs/render.md). gl_context.cc is the only file that includes GL/osmesa.h.
#include <memory>
#include <string>

namespace gimbal::render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void make_current() = 0;   // cheap when already current (several contexts may exist)
  virtual std::string backend() const = 0;
  std::string renderer, version;   // glGetString(GL_RENDERER / GL_VERSION)
};

// Sets up the environment (GALLIUM_DRIVER=llvmpipe when unset or not a known driver, which would
// otherwise crash OSMesa; the Mesa shader cache off unless configured), creates a core 3.3 context,
// makes it current and checks that the renderer is llvmpipe (RenderError otherwise, or when the
// context cannot be created).
std::unique_ptr<GlContext> create_headless_context();

}  // namespace gimbal::render
