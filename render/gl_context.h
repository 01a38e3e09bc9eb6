#pragma once
// A headless OpenGL 3.3+ core context. The renderer never draws to the context's own framebuffer
// (it renders into its own FBOs), so a backend only has to make a context current and give the
// GL functions (gl_api.h). Backends, chosen at run time by GIMBAL_GL (docs/render.md):
//   osmesa      Mesa's OSMesa (libOSMesa.so.8; Mesa 25.1 removed it), llvmpipe
//   egl         EGL on Mesa's surfaceless platform with software rendering (LIBGL_ALWAYS_SOFTWARE),
//               llvmpipe: the same pixels as osmesa
//   egl-device  EGL on the first EGL device (a GPU and its driver, e.g. NVIDIA's)
//   auto        (default) osmesa when libOSMesa loads, else egl
// Both libraries are opened with dlopen: a machine without OSMesa runs the egl backend.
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

// The backend GIMBAL_GL names ("" or "auto" when unset), checked: InputError for an unknown name.
std::string requested_gl_backend();

// Sets up the environment (GALLIUM_DRIVER=llvmpipe when unset or not a known driver, which would
// otherwise crash OSMesa; the Mesa shader cache off unless configured), creates a core 3.3 context
// on the backend (`backend` empty: GIMBAL_GL), makes it current, loads the GL functions and checks
// that a software backend renders with llvmpipe (RenderError otherwise, or when the context
// cannot be created, naming what failed).
std::unique_ptr<GlContext> create_headless_context(const std::string& backend = "");

}  // namespace gimbal::render
