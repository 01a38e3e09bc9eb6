#pragma once
// The OpenGL functions the renderer calls, loaded at run time through the context backend's
// GetProcAddress (gl_context.cc): nothing links libGL, libOpenGL or libOSMesa, so one binary runs
// on OSMesa (Mesa up to 25.0) and on EGL (surfaceless Mesa, or a GPU's driver through EGL devices).
// Include this instead of <GL/gl.h>: each glFoo below calls the current context's pointer.
#include <GL/glcorearb.h>

namespace gimbal::render::gl {

#define GIMBAL_GL_FUNCTIONS(X)                                                                          \
  X(PFNGLACTIVETEXTUREPROC, glActiveTexture) X(PFNGLATTACHSHADERPROC, glAttachShader)                  \
  X(PFNGLBINDBUFFERPROC, glBindBuffer) X(PFNGLBINDFRAMEBUFFERPROC, glBindFramebuffer)                  \
  X(PFNGLBINDRENDERBUFFERPROC, glBindRenderbuffer) X(PFNGLBINDTEXTUREPROC, glBindTexture)              \
  X(PFNGLBINDVERTEXARRAYPROC, glBindVertexArray) X(PFNGLBLENDFUNCPROC, glBlendFunc)                    \
  X(PFNGLBLITFRAMEBUFFERPROC, glBlitFramebuffer) X(PFNGLBUFFERDATAPROC, glBufferData)                  \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, glCheckFramebufferStatus) X(PFNGLCLEARPROC, glClear)              \
  X(PFNGLCLEARCOLORPROC, glClearColor) X(PFNGLCLEARDEPTHPROC, glClearDepth)                            \
  X(PFNGLCLIENTWAITSYNCPROC, glClientWaitSync) X(PFNGLCOMPILESHADERPROC, glCompileShader)              \
  X(PFNGLCREATEPROGRAMPROC, glCreateProgram) X(PFNGLCREATESHADERPROC, glCreateShader)                  \
  X(PFNGLCULLFACEPROC, glCullFace) X(PFNGLDELETEBUFFERSPROC, glDeleteBuffers)                          \
  X(PFNGLDELETEFRAMEBUFFERSPROC, glDeleteFramebuffers) X(PFNGLDELETEPROGRAMPROC, glDeleteProgram)      \
  X(PFNGLDELETERENDERBUFFERSPROC, glDeleteRenderbuffers) X(PFNGLDELETESHADERPROC, glDeleteShader)      \
  X(PFNGLDELETESYNCPROC, glDeleteSync) X(PFNGLDELETETEXTURESPROC, glDeleteTextures)                    \
  X(PFNGLDELETEVERTEXARRAYSPROC, glDeleteVertexArrays) X(PFNGLDEPTHFUNCPROC, glDepthFunc)              \
  X(PFNGLDEPTHMASKPROC, glDepthMask) X(PFNGLDISABLEPROC, glDisable) X(PFNGLDRAWARRAYSPROC, glDrawArrays) \
  X(PFNGLDRAWBUFFERPROC, glDrawBuffer) X(PFNGLDRAWELEMENTSPROC, glDrawElements)                        \
  X(PFNGLENABLEPROC, glEnable) X(PFNGLENABLEVERTEXATTRIBARRAYPROC, glEnableVertexAttribArray)          \
  X(PFNGLFENCESYNCPROC, glFenceSync) X(PFNGLFINISHPROC, glFinish)                                      \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, glFramebufferRenderbuffer)                                       \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, glFramebufferTexture2D) X(PFNGLGENBUFFERSPROC, glGenBuffers)        \
  X(PFNGLGENFRAMEBUFFERSPROC, glGenFramebuffers) X(PFNGLGENRENDERBUFFERSPROC, glGenRenderbuffers)      \
  X(PFNGLGENTEXTURESPROC, glGenTextures) X(PFNGLGENVERTEXARRAYSPROC, glGenVertexArrays)                \
  X(PFNGLGETERRORPROC, glGetError) X(PFNGLGETINTEGERVPROC, glGetIntegerv)                              \
  X(PFNGLGETPROGRAMINFOLOGPROC, glGetProgramInfoLog) X(PFNGLGETPROGRAMIVPROC, glGetProgramiv)          \
  X(PFNGLGETSHADERINFOLOGPROC, glGetShaderInfoLog) X(PFNGLGETSHADERIVPROC, glGetShaderiv)              \
  X(PFNGLGETSTRINGPROC, glGetString) X(PFNGLGETUNIFORMLOCATIONPROC, glGetUniformLocation)              \
  X(PFNGLLINEWIDTHPROC, glLineWidth) X(PFNGLLINKPROGRAMPROC, glLinkProgram)                            \
  X(PFNGLPIXELSTOREIPROC, glPixelStorei) X(PFNGLPOLYGONMODEPROC, glPolygonMode)                        \
  X(PFNGLPOLYGONOFFSETPROC, glPolygonOffset) X(PFNGLREADBUFFERPROC, glReadBuffer)                      \
  X(PFNGLREADPIXELSPROC, glReadPixels) X(PFNGLRENDERBUFFERSTORAGEPROC, glRenderbufferStorage)          \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, glRenderbufferStorageMultisample)                         \
  X(PFNGLSCISSORPROC, glScissor) X(PFNGLSHADERSOURCEPROC, glShaderSource)                              \
  X(PFNGLTEXIMAGE2DPROC, glTexImage2D) X(PFNGLTEXPARAMETERFVPROC, glTexParameterfv)                    \
  X(PFNGLTEXPARAMETERIPROC, glTexParameteri) X(PFNGLUNIFORM1FPROC, glUniform1f)                        \
  X(PFNGLUNIFORM1IPROC, glUniform1i) X(PFNGLUNIFORM2FPROC, glUniform2f)                                \
  X(PFNGLUNIFORM3FVPROC, glUniform3fv) X(PFNGLUNIFORM4FVPROC, glUniform4fv)                            \
  X(PFNGLUNIFORMMATRIX3FVPROC, glUniformMatrix3fv) X(PFNGLUNIFORMMATRIX4FVPROC, glUniformMatrix4fv)    \
  X(PFNGLUSEPROGRAMPROC, glUseProgram) X(PFNGLVERTEXATTRIBPOINTERPROC, glVertexAttribPointer)          \
  X(PFNGLVIEWPORTPROC, glViewport)

struct Api {
#define GIMBAL_GL_MEMBER(type, name) type name = nullptr;
  GIMBAL_GL_FUNCTIONS(GIMBAL_GL_MEMBER)
#undef GIMBAL_GL_MEMBER
};

// The functions of the current context (set by GlContext::make_current on this thread).
extern thread_local const Api* current;

// Fills `api` through `get` (a GetProcAddress); returns the name of the first function missing,
// or "" when every one was found.
using ProcLoader = void* (*)(const char* name);
const char* load(Api& api, ProcLoader get);

}  // namespace gimbal::render::gl

#ifndef GIMBAL_GL_NO_MACROS
#define GIMBAL_GL_CALL(type, name) ::gimbal::render::gl::current->name
#define glActiveTexture GIMBAL_GL_CALL(, glActiveTexture)
#define glAttachShader GIMBAL_GL_CALL(, glAttachShader)
#define glBindBuffer GIMBAL_GL_CALL(, glBindBuffer)
#define glBindFramebuffer GIMBAL_GL_CALL(, glBindFramebuffer)
#define glBindRenderbuffer GIMBAL_GL_CALL(, glBindRenderbuffer)
#define glBindTexture GIMBAL_GL_CALL(, glBindTexture)
#define glBindVertexArray GIMBAL_GL_CALL(, glBindVertexArray)
#define glBlendFunc GIMBAL_GL_CALL(, glBlendFunc)
#define glBlitFramebuffer GIMBAL_GL_CALL(, glBlitFramebuffer)
#define glBufferData GIMBAL_GL_CALL(, glBufferData)
#define glCheckFramebufferStatus GIMBAL_GL_CALL(, glCheckFramebufferStatus)
#define glClear GIMBAL_GL_CALL(, glClear)
#define glClearColor GIMBAL_GL_CALL(, glClearColor)
#define glClearDepth GIMBAL_GL_CALL(, glClearDepth)
#define glClientWaitSync GIMBAL_GL_CALL(, glClientWaitSync)
#define glCompileShader GIMBAL_GL_CALL(, glCompileShader)
#define glCreateProgram GIMBAL_GL_CALL(, glCreateProgram)
#define glCreateShader GIMBAL_GL_CALL(, glCreateShader)
#define glCullFace GIMBAL_GL_CALL(, glCullFace)
#define glDeleteBuffers GIMBAL_GL_CALL(, glDeleteBuffers)
#define glDeleteFramebuffers GIMBAL_GL_CALL(, glDeleteFramebuffers)
#define glDeleteProgram GIMBAL_GL_CALL(, glDeleteProgram)
#define glDeleteRenderbuffers GIMBAL_GL_CALL(, glDeleteRenderbuffers)
#define glDeleteShader GIMBAL_GL_CALL(, glDeleteShader)
#define glDeleteSync GIMBAL_GL_CALL(, glDeleteSync)
#define glDeleteTextures GIMBAL_GL_CALL(, glDeleteTextures)
#define glDeleteVertexArrays GIMBAL_GL_CALL(, glDeleteVertexArrays)
#define glDepthFunc GIMBAL_GL_CALL(, glDepthFunc)
#define glDepthMask GIMBAL_GL_CALL(, glDepthMask)
#define glDisable GIMBAL_GL_CALL(, glDisable)
#define glDrawArrays GIMBAL_GL_CALL(, glDrawArrays)
#define glDrawBuffer GIMBAL_GL_CALL(, glDrawBuffer)
#define glDrawElements GIMBAL_GL_CALL(, glDrawElements)
#define glEnable GIMBAL_GL_CALL(, glEnable)
#define glEnableVertexAttribArray GIMBAL_GL_CALL(, glEnableVertexAttribArray)
#define glFenceSync GIMBAL_GL_CALL(, glFenceSync)
#define glFinish GIMBAL_GL_CALL(, glFinish)
#define glFramebufferRenderbuffer GIMBAL_GL_CALL(, glFramebufferRenderbuffer)
#define glFramebufferTexture2D GIMBAL_GL_CALL(, glFramebufferTexture2D)
#define glGenBuffers GIMBAL_GL_CALL(, glGenBuffers)
#define glGenFramebuffers GIMBAL_GL_CALL(, glGenFramebuffers)
#define glGenRenderbuffers GIMBAL_GL_CALL(, glGenRenderbuffers)
#define glGenTextures GIMBAL_GL_CALL(, glGenTextures)
#define glGenVertexArrays GIMBAL_GL_CALL(, glGenVertexArrays)
#define glGetError GIMBAL_GL_CALL(, glGetError)
#define glGetIntegerv GIMBAL_GL_CALL(, glGetIntegerv)
#define glGetProgramInfoLog GIMBAL_GL_CALL(, glGetProgramInfoLog)
#define glGetProgramiv GIMBAL_GL_CALL(, glGetProgramiv)
#define glGetShaderInfoLog GIMBAL_GL_CALL(, glGetShaderInfoLog)
#define glGetShaderiv GIMBAL_GL_CALL(, glGetShaderiv)
#define glGetString GIMBAL_GL_CALL(, glGetString)
#define glGetUniformLocation GIMBAL_GL_CALL(, glGetUniformLocation)
#define glLineWidth GIMBAL_GL_CALL(, glLineWidth)
#define glLinkProgram GIMBAL_GL_CALL(, glLinkProgram)
#define glPixelStorei GIMBAL_GL_CALL(, glPixelStorei)
#define glPolygonMode GIMBAL_GL_CALL(, glPolygonMode)
#define glPolygonOffset GIMBAL_GL_CALL(, glPolygonOffset)
#define glReadBuffer GIMBAL_GL_CALL(, glReadBuffer)
#define glReadPixels GIMBAL_GL_CALL(, glReadPixels)
#define glRenderbufferStorage GIMBAL_GL_CALL(, glRenderbufferStorage)
#define glRenderbufferStorageMultisample GIMBAL_GL_CALL(, glRenderbufferStorageMultisample)
#define glScissor GIMBAL_GL_CALL(, glScissor)
#define glShaderSource GIMBAL_GL_CALL(, glShaderSource)
#define glTexImage2D GIMBAL_GL_CALL(, glTexImage2D)
#define glTexParameterfv GIMBAL_GL_CALL(, glTexParameterfv)
#define glTexParameteri GIMBAL_GL_CALL(, glTexParameteri)
#define glUniform1f GIMBAL_GL_CALL(, glUniform1f)
#define glUniform1i GIMBAL_GL_CALL(, glUniform1i)
#define glUniform2f GIMBAL_GL_CALL(, glUniform2f)
#define glUniform3fv GIMBAL_GL_CALL(, glUniform3fv)
#define glUniform4fv GIMBAL_GL_CALL(, glUniform4fv)
#define glUniformMatrix3fv GIMBAL_GL_CALL(, glUniformMatrix3fv)
#define glUniformMatrix4fv GIMBAL_GL_CALL(, glUniformMatrix4fv)
#define glUseProgram GIMBAL_GL_CALL(, glUseProgram)
#define glVertexAttribPointer GIMBAL_GL_CALL(, glVertexAttribPointer)
#define glViewport GIMBAL_GL_CALL(, glViewport)
#endif
