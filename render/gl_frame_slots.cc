// GlRenderer's frame slots (render/gl_renderer.h, "frames in flight"): two MSAA targets with their
// resolve targets, the fences of the work queued on each, and the read back.
#include <cstring>

#include "common/errors.h"
#include "render/gl_api.h"
#include "render/gl_renderer.h"
#include "render/gl_shaders.h"

namespace gimbal::render {

void GlRenderer::destroy_targets() {
  if (!marker_fbo_) return;
  for (int i = 0; i < 2; ++i) discard(i);
  glDeleteFramebuffers(2, msaa_fbo_);
  glDeleteFramebuffers(2, resolve_fbo_);
  glDeleteFramebuffers(1, &marker_fbo_);
  glDeleteRenderbuffers(2, msaa_color_);
  glDeleteRenderbuffers(2, msaa_depth_);
  glDeleteRenderbuffers(2, resolve_color_);
  glDeleteRenderbuffers(1, &marker_color_);
  marker_fbo_ = 0;
}

namespace {
unsigned colour_fbo(int width, int height, unsigned& colour) {
  glGenRenderbuffers(1, &colour);
  glBindRenderbuffer(GL_RENDERBUFFER, colour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  unsigned fbo = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw RenderError("OpenGL: resolve framebuffer incomplete");
  return fbo;
}
}  // namespace

void GlRenderer::create_targets() {
  destroy_targets();
  for (int i = 0; i < 2; ++i) {
    glGenRenderbuffers(1, &msaa_color_[i]);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_color_[i]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width_, height_);
    glGenRenderbuffers(1, &msaa_depth_[i]);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth_[i]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH24_STENCIL8, width_, height_);
    glGenFramebuffers(1, &msaa_fbo_[i]);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_[i]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color_[i]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, msaa_depth_[i]);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError("OpenGL: multisample framebuffer incomplete");
    resolve_fbo_[i] = colour_fbo(width_, height_, resolve_color_[i]);
  }
  marker_fbo_ = colour_fbo(1, 1, marker_color_);
  slot_ = 0;
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_[slot_]);
  check_gl("framebuffer set-up");
}

void* GlRenderer::fence_after_marker() {
  // llvmpipe signals a scene's fence a moment before it drops the scene's references to its
  // resources; sampling or mapping one in that moment finishes all queued work. A 1-pixel clear
  // gets a scene of its own, and its fence comes after the previous scene has let go.
  glBindFramebuffer(GL_FRAMEBUFFER, marker_fbo_);
  glClear(GL_COLOR_BUFFER_BIT);
  return glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);   // flushes: the threads start on it
}

int GlRenderer::end_frame() {
  context_->make_current();
  const int slot = slot_;
  if (drawn_[slot]) throw RenderError("renderer: end_frame() twice without drawing");
  drawn_[slot] = fence_after_marker();
  slot_ ^= 1;
  check_gl("end of frame");
  return slot;
}

int GlRenderer::resolve(int slot) {
  context_->make_current();
  if (slot < 0 || slot > 1 || !drawn_[slot]) throw RenderError("renderer: resolve of a slot with nothing drawn");
  if (resolved_[slot]) throw RenderError("renderer: resolve into a slot whose frame was not read");
  const GLsync drawn = static_cast<GLsync>(drawn_[slot]);
  glClientWaitSync(drawn, 0, GL_TIMEOUT_IGNORED);   // else the blit's sampling finishes everything queued
  glDeleteSync(drawn);
  drawn_[slot] = nullptr;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_[slot]);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_[slot]);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  resolved_[slot] = fence_after_marker();
  check_gl("resolve");
  return slot;
}

void GlRenderer::read(int slot, Image& out, int channels) {
  context_->make_current();
  if (slot < 0 || slot > 1 || !resolved_[slot]) throw RenderError("renderer: read of a slot with nothing resolved");
  const GLsync resolved = static_cast<GLsync>(resolved_[slot]);
  glClientWaitSync(resolved, 0, GL_TIMEOUT_IGNORED);
  glDeleteSync(resolved);
  resolved_[slot] = nullptr;
  // The draw framebuffer (which ReadPixels makes llvmpipe's render target) is the marker, not the slot.
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, marker_fbo_);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_[slot]);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  const size_t row = size_t(width_) * channels;
  readback_.resize(row * height_);
  glReadPixels(0, 0, width_, height_, channels == 4 ? GL_RGBA : GL_RGB, GL_UNSIGNED_BYTE, readback_.data());
  check_gl("read back");
  if (out.width != width_ || out.height != height_ || out.channels != channels) out = Image(width_, height_, channels);
  for (int y = 0; y < height_; ++y)
    std::memcpy(&out.pixels[size_t(y) * row], &readback_[size_t(height_ - 1 - y) * row], row);
}

void GlRenderer::discard(int slot) noexcept {
  if (slot < 0 || slot > 1 || (!drawn_[slot] && !resolved_[slot])) return;
  try {
    context_->make_current();
  } catch (...) {
    return;
  }
  for (void** f : {&drawn_[slot], &resolved_[slot]})   // GL keeps the order: later work comes after
    if (*f) {
      glDeleteSync(static_cast<GLsync>(*f));
      *f = nullptr;
    }
}

}  // namespace gimbal::render
