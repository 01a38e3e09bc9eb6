// The GL context and the renderer give back what they take: creating and destroying them again and
// again does not grow the heap. This is what the sanitizer stage's leak suppression for Mesa
// (cmake/lsan.supp: every allocation made inside libOSMesa) would otherwise hide: OSMesa keeps
// about 160 bytes per context in a static list by design (104 + 56 bytes, LeakSanitizer's
// count), while a context that is never destroyed keeps megabytes (the test prints the figures).
#include <gtest/gtest.h>

#include <malloc.h>

#include <cstddef>
#include <cstdio>

#include "render/gl_context.h"
#include "render/gl_renderer.h"
#include "tests/unit/render/render_test_support.h"

#if defined(__SANITIZE_ADDRESS__)
#define GIMBAL_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GIMBAL_ASAN 1
#endif
#endif
#ifdef GIMBAL_ASAN
// The sanitizer runtime's count of live heap bytes (declared in clang's
// <sanitizer/allocator_interface.h>, which GCC does not ship; libasan has it).
extern "C" std::size_t __sanitizer_get_current_allocated_bytes();
#endif

namespace gimbal::render {
namespace {

// Bytes of heap in use now (ASan's allocator under the sanitizers, glibc's otherwise).
double heap_bytes() {
#ifdef GIMBAL_ASAN
  return double(__sanitizer_get_current_allocated_bytes());
#else
  return double(mallinfo2().uordblks);
#endif
}

template <class Make>
double growth_per_cycle(Make make, int cycles) {
  make();  // the first: Mesa's process-wide state (LLVM, the state tracker) is set up once
  const double before = heap_bytes();
  for (int k = 0; k < cycles; ++k) make();
  return (heap_bytes() - before) / cycles;
}

// Growth per cycle allowed: allocator noise (glibc's counts cover its main arena only, and
// llvmpipe's threads come and go with each context) and Mesa's static per-context records, far
// below the megabytes a context kept alive holds (measured: 2.7 MB; 3 to 11 kB per cycle of either).
constexpr double kNoise = 32768;

TEST(GlTeardown, ContextsDoNotLeak) {
  const double per_context = growth_per_cycle([] { create_headless_context(); }, 10);
  // What a context kept alive costs, so the bound means something.
  std::vector<std::unique_ptr<GlContext>> kept;
  const double per_kept = growth_per_cycle([&] { kept.push_back(create_headless_context()); }, 3);
  std::printf("heap growth per context: %.0f bytes created and destroyed, %.0f bytes kept\n", per_context, per_kept);
  EXPECT_LT(per_context, kNoise);
  EXPECT_LT(per_context, 0.02 * per_kept);
}

TEST(GlTeardown, RenderersDoNotLeak) {
  // A renderer and a frame drawn with it: its context, shaders, framebuffers, textures, buffers.
  const RunData run = read_run(test::case_dir("pendulum"));
  const double per_renderer = growth_per_cycle([&] {
    GlRenderer gl;
    MeshLibrary meshes;
    const SceneBuilder scene(run, meshes, SceneOptions());
    FrameRenderer fr(gl, scene);
    Image out;
    fr.render(0, {"iso"}, 64, 48, FrameStyle(), out);
  }, 3);
  std::printf("heap growth per renderer created and destroyed: %.0f bytes\n", per_renderer);
  EXPECT_LT(per_renderer, kNoise);
}

}  // namespace
}  // namespace gimbal::render
