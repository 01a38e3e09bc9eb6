#include "render/gl_context.h"

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "common/errors.h"
#define GIMBAL_GL_NO_MACROS   // the Api members have the GL functions' names
#include "render/gl_api.h"

namespace gimbal::render {

namespace gl {
thread_local const Api* current = nullptr;

const char* load(Api& api, ProcLoader get) {
#define GIMBAL_GL_LOAD(type, name)                                   \
  api.name = reinterpret_cast<type>(get(#name));                     \
  if (!api.name) return #name;
  GIMBAL_GL_FUNCTIONS(GIMBAL_GL_LOAD)
#undef GIMBAL_GL_LOAD
  return "";
}
}  // namespace gl

namespace {

void prepare_environment() {
  // An unknown GALLIUM_DRIVER (swr, zink, typos) makes OSMesaCreateContextAttribs segfault.
  const char* driver = std::getenv("GALLIUM_DRIVER");
  if (!driver || (std::strcmp(driver, "llvmpipe") != 0 && std::strcmp(driver, "softpipe") != 0))
    setenv("GALLIUM_DRIVER", "llvmpipe", 1);
  // Keep Mesa from writing a shader cache into $HOME, unless the user pointed it somewhere.
  if (!std::getenv("MESA_SHADER_CACHE_DIR") && !std::getenv("MESA_SHADER_CACHE_DISABLE"))
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
}

// A shared library opened once for the process (never closed: Mesa keeps threads in it).
void* open_library(const char* name) {
  static std::vector<std::pair<std::string, void*>> opened;
  for (const auto& [n, h] : opened)
    if (n == name) return h;
  void* h = dlopen(name, RTLD_NOW | RTLD_LOCAL);
  if (h) opened.emplace_back(name, h);
  return h;
}
template <class F>
F symbol(void* lib, const char* name) {
  return reinterpret_cast<F>(dlsym(lib, name));
}

// --- OSMesa (the few declarations of GL/osmesa.h it needs, so the build does not need it) ---
constexpr int kOsmesaFormat = 0x22, kOsmesaDepthBits = 0x30, kOsmesaStencilBits = 0x31, kOsmesaProfile = 0x33,
              kOsmesaCoreProfile = 0x34, kOsmesaMajor = 0x36, kOsmesaMinor = 0x37, kGlRgba = 0x1908;
using OsmesaContextHandle = void*;
struct OsMesaLib {
  OsmesaContextHandle (*create)(const int*, OsmesaContextHandle) = nullptr;
  unsigned char (*make_current)(OsmesaContextHandle, void*, unsigned, int, int) = nullptr;
  void (*destroy)(OsmesaContextHandle) = nullptr;
  void* (*get_proc)(const char*) = nullptr;
};
const OsMesaLib* osmesa_library() {
  static OsMesaLib lib;
  static bool tried = false;
  if (!tried) {
    tried = true;
    if (void* h = open_library("libOSMesa.so.8")) {
      lib.create = symbol<decltype(lib.create)>(h, "OSMesaCreateContextAttribs");
      lib.make_current = symbol<decltype(lib.make_current)>(h, "OSMesaMakeCurrent");
      lib.destroy = symbol<decltype(lib.destroy)>(h, "OSMesaDestroyContext");
      lib.get_proc = symbol<decltype(lib.get_proc)>(h, "OSMesaGetProcAddress");
    }
  }
  return lib.create && lib.make_current && lib.destroy && lib.get_proc ? &lib : nullptr;
}

class OsMesaContext final : public GlContext {
 public:
  explicit OsMesaContext(const OsMesaLib& lib) : lib_(lib) {
    const int attribs[] = {kOsmesaFormat, kGlRgba, kOsmesaDepthBits, 24, kOsmesaStencilBits, 8, kOsmesaProfile,
                           kOsmesaCoreProfile, kOsmesaMajor, 3, kOsmesaMinor, 3, 0};
    ctx_ = lib_.create(attribs, nullptr);
    if (!ctx_) throw RenderError("OSMesa: cannot create an OpenGL 3.3 core context");
    buffer_.assign(4 * 4 * 4, 0);   // never drawn into (the renderer uses FBOs): tiny
    make_current();
    static ProcLoader_t loader = nullptr;
    loader = lib_.get_proc;
    const char* missing = gl::load(api_, [](const char* n) { return loader(n); });
    if (*missing) throw RenderError(std::string("OSMesa: no OpenGL function ") + missing);
  }
  ~OsMesaContext() override {
    if (current_ == this) current_ = nullptr;
    if (gl::current == &api_) gl::current = nullptr;
    lib_.destroy(ctx_);
  }
  void make_current() override {
    gl::current = &api_;
    if (current_ == this) return;   // renderers call this before every piece of work
    if (!lib_.make_current(ctx_, buffer_.data(), 0x1401 /* GL_UNSIGNED_BYTE */, 4, 4))
      throw RenderError("OSMesa: OSMesaMakeCurrent failed");
    current_ = this;
  }
  std::string backend() const override { return "osmesa"; }

 private:
  using ProcLoader_t = void* (*)(const char*);
  const OsMesaLib& lib_;
  OsmesaContextHandle ctx_ = nullptr;
  std::vector<unsigned char> buffer_;
  gl::Api api_;
  static thread_local OsMesaContext* current_;
};
thread_local OsMesaContext* OsMesaContext::current_ = nullptr;

// --- EGL: surfaceless Mesa (software) or an EGL device ---
struct EglLib {
  PFNEGLGETPROCADDRESSPROC get_proc = nullptr;
  PFNEGLINITIALIZEPROC initialize = nullptr;
  PFNEGLTERMINATEPROC terminate = nullptr;
  PFNEGLBINDAPIPROC bind_api = nullptr;
  PFNEGLCHOOSECONFIGPROC choose_config = nullptr;
  PFNEGLCREATECONTEXTPROC create_context = nullptr;
  PFNEGLDESTROYCONTEXTPROC destroy_context = nullptr;
  PFNEGLMAKECURRENTPROC make_current = nullptr;
  PFNEGLGETERRORPROC get_error = nullptr;
  PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display = nullptr;
  PFNEGLQUERYDEVICESEXTPROC query_devices = nullptr;
};
const EglLib* egl_library() {
  static EglLib lib;
  static bool tried = false;
  if (!tried) {
    tried = true;
    if (void* h = open_library("libEGL.so.1")) {
      lib.get_proc = symbol<PFNEGLGETPROCADDRESSPROC>(h, "eglGetProcAddress");
      lib.initialize = symbol<PFNEGLINITIALIZEPROC>(h, "eglInitialize");
      lib.terminate = symbol<PFNEGLTERMINATEPROC>(h, "eglTerminate");
      lib.bind_api = symbol<PFNEGLBINDAPIPROC>(h, "eglBindAPI");
      lib.choose_config = symbol<PFNEGLCHOOSECONFIGPROC>(h, "eglChooseConfig");
      lib.create_context = symbol<PFNEGLCREATECONTEXTPROC>(h, "eglCreateContext");
      lib.destroy_context = symbol<PFNEGLDESTROYCONTEXTPROC>(h, "eglDestroyContext");
      lib.make_current = symbol<PFNEGLMAKECURRENTPROC>(h, "eglMakeCurrent");
      lib.get_error = symbol<PFNEGLGETERRORPROC>(h, "eglGetError");
      if (lib.get_proc) {
        lib.get_platform_display =
            reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(lib.get_proc("eglGetPlatformDisplayEXT"));
        lib.query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(lib.get_proc("eglQueryDevicesEXT"));
      }
    }
  }
  return lib.get_proc && lib.initialize && lib.create_context && lib.make_current && lib.get_platform_display ? &lib
                                                                                                              : nullptr;
}

class EglContext final : public GlContext {
 public:
  EglContext(const EglLib& lib, bool device) : lib_(lib), device_(device) {
    if (device) {
      EGLDeviceEXT devices[8];
      EGLint n = 0;
      if (!lib_.query_devices || !lib_.query_devices(8, devices, &n) || n < 1)
        throw RenderError("EGL: no EGL device (GIMBAL_GL=egl-device needs a GPU with an EGL driver)");
      dpy_ = lib_.get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
    } else {
      dpy_ = lib_.get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    }
    EGLint major = 0, minor = 0;
    if (dpy_ == EGL_NO_DISPLAY || !lib_.initialize(dpy_, &major, &minor))
      throw RenderError(std::string("EGL: cannot open the ") + (device ? "device" : "surfaceless Mesa") +
                        " display (is libegl-mesa0 installed?), error " + hex(lib_.get_error()));
    if (!lib_.bind_api(EGL_OPENGL_API)) throw RenderError("EGL: no desktop OpenGL API");
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
                              EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    ctx_ = lib_.create_context(dpy_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    if (ctx_ == EGL_NO_CONTEXT) {   // a driver without EGL_KHR_no_config_context: any pbuffer config
      const EGLint want[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      EGLConfig config;
      EGLint count = 0;
      if (lib_.choose_config(dpy_, want, &config, 1, &count) && count > 0)
        ctx_ = lib_.create_context(dpy_, config, EGL_NO_CONTEXT, attribs);
    }
    if (ctx_ == EGL_NO_CONTEXT) throw RenderError("EGL: cannot create an OpenGL 3.3 core context, error " + hex(lib_.get_error()));
    make_current();
    static PFNEGLGETPROCADDRESSPROC loader = nullptr;
    loader = lib_.get_proc;
    const char* missing = gl::load(api_, [](const char* n) { return reinterpret_cast<void*>(loader(n)); });
    if (*missing) throw RenderError(std::string("EGL: no OpenGL function ") + missing);
  }
  ~EglContext() override {
    if (current_ == this) {
      lib_.make_current(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      current_ = nullptr;
    }
    if (gl::current == &api_) gl::current = nullptr;
    lib_.destroy_context(dpy_, ctx_);
  }
  void make_current() override {
    gl::current = &api_;
    if (current_ == this) return;
    if (!lib_.make_current(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_))
      throw RenderError("EGL: eglMakeCurrent failed, error " + hex(lib_.get_error()));
    current_ = this;
  }
  std::string backend() const override { return device_ ? "egl-device" : "egl"; }

 private:
  static std::string hex(EGLint e) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04x", unsigned(e));
    return buf;
  }
  const EglLib& lib_;
  bool device_;
  EGLDisplay dpy_ = EGL_NO_DISPLAY;
  EGLContext ctx_ = EGL_NO_CONTEXT;
  gl::Api api_;
  static thread_local EglContext* current_;
};
thread_local EglContext* EglContext::current_ = nullptr;

}  // namespace

std::string requested_gl_backend() {
  const char* env = std::getenv("GIMBAL_GL");
  const std::string b = env ? env : "";
  if (b.empty() || b == "auto" || b == "osmesa" || b == "egl" || b == "egl-device") return b.empty() ? "auto" : b;
  throw InputError("GIMBAL_GL=" + b + ": expected osmesa, egl, egl-device or auto");
}

std::unique_ptr<GlContext> create_headless_context(const std::string& requested) {
  prepare_environment();
  std::string backend = requested.empty() ? requested_gl_backend() : requested;
  if (backend == "auto") backend = osmesa_library() ? "osmesa" : "egl";
  std::unique_ptr<GlContext> ctx;
  if (backend == "osmesa") {
    const OsMesaLib* lib = osmesa_library();
    if (!lib) throw RenderError("OSMesa: cannot load libOSMesa.so.8 (install libosmesa6, or use GIMBAL_GL=egl)");
    ctx = std::make_unique<OsMesaContext>(*lib);
  } else {
    // Software rendering on the surfaceless platform, whatever GPU the machine has.
    if (backend == "egl" && !std::getenv("LIBGL_ALWAYS_SOFTWARE")) setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
    const EglLib* lib = egl_library();
    if (!lib) throw RenderError("EGL: cannot load libEGL.so.1 with eglGetPlatformDisplayEXT (install libegl1 and libegl-mesa0)");
    ctx = std::make_unique<EglContext>(*lib, backend == "egl-device");
  }
  const char* r = reinterpret_cast<const char*>(gl::current->glGetString(GL_RENDERER));
  const char* v = reinterpret_cast<const char*>(gl::current->glGetString(GL_VERSION));
  ctx->renderer = r ? r : "";
  ctx->version = v ? v : "";
  const bool soft = std::getenv("GALLIUM_DRIVER") && std::strcmp(std::getenv("GALLIUM_DRIVER"), "softpipe") == 0;
  if (backend != "egl-device" && !soft && ctx->renderer.find("llvmpipe") == std::string::npos)
    throw RenderError("OpenGL renderer is \"" + ctx->renderer + "\", expected llvmpipe (Mesa software rendering)");
  return ctx;
}

}  // namespace gimbal::render
