#pragma once
// The GLSL 330 programs of GlRenderer (render/gl_renderer.h): meshes lit by the camera's lights
// (with and without the shadow-map lookup), the shadow depth pass, the endless ground grid, the sky
// by view elevation and flat lines. Linked in the current GL context. And check_gl, shared by the
// renderer's files.

namespace gimbal::render {

struct GlPrograms {
  unsigned mesh = 0, mesh_plain = 0;      // with / without shadows
  unsigned depth = 0;                     // the shadow map's depth pass
  unsigned ground = 0, ground_plain = 0;  // with / without shadows
  unsigned sky = 0, line = 0;
};

// Compiles and links every program; RenderError with the GLSL log on failure.
GlPrograms link_programs();

// Throws RenderError naming `where` when glGetError reports an error.
void check_gl(const char* where);

}  // namespace gimbal::render
