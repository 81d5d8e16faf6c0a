#define GL_GLEXT_PROTOTYPES 1
#include "renderer/raster/gl_context.hpp"

#include <GL/osmesa.h>
#include <GL/glcorearb.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <mutex>

#include "dynamics/core/error.hpp"

namespace glint::render::gl {

namespace {

// Set once exit() has begun. Worker threads of a thread pool (TBB's) may be joined only while
// the shared libraries are finalised, after Mesa's own clean-up: their contexts are then left
// to the ending process instead of calling into a finalised libOSMesa (a crash at exit).
std::atomic<bool> g_exiting{false};

void note_exit() { g_exiting = true; }

std::unique_ptr<ThreadContext> create_context() {
  static std::once_flag once;
  std::call_once(once, [] { std::atexit(note_exit); });
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                         OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx)
    throw ComputeError(ErrorCode::opengl, "could not create an OpenGL 4.5 core context with OSMesa (Mesa llvmpipe; "
                                 "package libosmesa6): the raster engine needs it");
  auto tc = std::make_unique<ThreadContext>();
  tc->osmesa = ctx;
  tc->dummy.assign(4, 0);
  if (!OSMesaMakeCurrent(ctx, tc->dummy.data(), GL_UNSIGNED_BYTE, 1, 1))
    throw ComputeError(ErrorCode::opengl, "OSMesaMakeCurrent failed for the raster engine's context");
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  tc->version = version ? version : "";
  tc->renderer = renderer ? renderer : "";
  int major = 0, minor = 0;
  if (std::sscanf(tc->version.c_str(), "%d.%d", &major, &minor) != 2 || major * 10 + minor < 45)
    throw ComputeError(ErrorCode::opengl, "the raster engine needs OpenGL 4.5 core; OSMesa gives '" + tc->version + "' (" +
                                     tc->renderer + ")");
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &tc->max_renderbuffer_size);
  return tc;
}

}  // namespace

ThreadContext::~ThreadContext() {
  if (!osmesa || g_exiting) return;
  auto* ctx = static_cast<OSMesaContext>(osmesa);
  if (OSMesaMakeCurrent(ctx, dummy.data(), GL_UNSIGNED_BYTE, 1, 1)) {
    for (auto& m : meshes) {
      glDeleteBuffers(1, &m.vbo);
      glDeleteVertexArrays(1, &m.vao);
    }
    if (shadow_program) glDeleteProgram(shadow_program);
    if (gbuffer_program) glDeleteProgram(gbuffer_program);
  }
  OSMesaDestroyContext(ctx);
}

ThreadContext& this_thread_context() {
  thread_local std::unique_ptr<ThreadContext> tc;
  if (!tc) tc = create_context();
  // Another library on this thread may have made its own context current: re-assert ours.
  if (OSMesaGetCurrentContext() != static_cast<OSMesaContext>(tc->osmesa) &&
      !OSMesaMakeCurrent(static_cast<OSMesaContext>(tc->osmesa), tc->dummy.data(), GL_UNSIGNED_BYTE, 1, 1))
    throw ComputeError(ErrorCode::opengl, "OSMesaMakeCurrent failed for the raster engine's context");
  return *tc;
}

void check_gl(const char* where) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", e);
    throw ComputeError(ErrorCode::opengl, std::string(where) + ": OpenGL error " + code);
  }
}

namespace {
unsigned compile(GLenum kind, const char* src, const std::string& name) {
  const GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetShaderInfoLog(s, sizeof log - 1, nullptr, log);
    glDeleteShader(s);
    throw ComputeError(ErrorCode::opengl, "shader '" + name + "' does not compile: " + log);
  }
  return s;
}
}  // namespace

unsigned build_program(const char* vertex_src, const char* fragment_src, const std::string& name) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_src, name + ".vert");
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_src, name + ".frag");
  const GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetProgramInfoLog(p, sizeof log - 1, nullptr, log);
    glDeleteProgram(p);
    throw ComputeError(ErrorCode::opengl, "program '" + name + "' does not link: " + log);
  }
  return p;
}

}  // namespace glint::render::gl
