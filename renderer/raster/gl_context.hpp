#pragma once
// The calling thread's headless OpenGL 4.5 core context (Mesa OSMesa, llvmpipe; no display).
// A GL context is current on one thread at a time, so every thread that renders gets its own,
// created on first use and destroyed when the thread ends; nothing GL is shared across threads.
// Failures (no OSMesa context, GL older than 4.5, shader or framebuffer errors) are
// ComputeError(ErrorCode::opengl, …): exit 3, never a crash.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace glint::render::gl {

/// GL handles owned by one thread's context; the raster engine's per-thread resources.
struct ThreadContext {
  std::string version, renderer;  ///< glGetString(GL_VERSION / GL_RENDERER)
  int max_renderbuffer_size = 0;  ///< [px] GL_MAX_RENDERBUFFER_SIZE
  unsigned shadow_program = 0, gbuffer_program = 0;
  /// Per engine (by RasterEngine id): one vertex buffer of the model's triangles, expanded.
  struct Mesh {
    std::uint64_t engine_id = 0;
    unsigned vao = 0, vbo = 0;
    std::vector<int> first, count;  ///< vertex range of each part
  };
  std::vector<Mesh> meshes;  ///< a few at most (oldest dropped)
  ~ThreadContext();
  void* osmesa = nullptr;  ///< OSMesaContext
  std::vector<unsigned char> dummy;  ///< the 1×1 default framebuffer OSMesa needs
};

/// This thread's context, made current (created on first call). ComputeError on failure.
ThreadContext& this_thread_context();

/// Compiles and links a vertex + fragment program; ComputeError with the GL log on failure.
unsigned build_program(const char* vertex_src, const char* fragment_src, const std::string& name);

/// ComputeError(ErrorCode::opengl, where + GL error) if glGetError() reports one.
void check_gl(const char* where);

}  // namespace glint::render::gl
