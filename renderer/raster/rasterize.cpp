#define GL_GLEXT_PROTOTYPES 1
#include "renderer/raster/rasterize.hpp"

#include <GL/glcorearb.h>

#include <algorithm>
#include <array>

#include "dynamics/core/error.hpp"
#include "renderer/raster/gl_context.hpp"

namespace glint::render::raster {

namespace {

constexpr const char* kShadowVs = R"(#version 450 core
layout(location = 0) in vec3 pos_part;
uniform mat4 clip_from_part;
void main() { gl_Position = clip_from_part * vec4(pos_part, 1.0); }
)";
constexpr const char* kShadowFs = R"(#version 450 core
void main() {}
)";
constexpr const char* kGbufferVs = R"(#version 450 core
layout(location = 0) in vec3 pos_part;
layout(location = 1) in vec3 nrm_part;
uniform mat4 clip_from_part;
uniform mat4 body_from_part;
out vec3 p_body;
out vec3 n_part;
void main() {
  p_body = (body_from_part * vec4(pos_part, 1.0)).xyz;
  n_part = nrm_part;
  gl_Position = clip_from_part * vec4(pos_part, 1.0);
}
)";
constexpr const char* kGbufferFs = R"(#version 450 core
in vec3 p_body;
in vec3 n_part;
uniform float part_id;
layout(location = 0) out vec4 g0;
layout(location = 1) out vec4 g1;
void main() {
  g0 = vec4(p_body, part_id + 1.0);
  g1 = vec4(n_part, float(gl_PrimitiveID));
}
)";

using Mat4 = std::array<float, 16>;  // column-major

// clip = P * body_from_part: P maps body coordinates to clip space for the camera's pixel grid
// (x right, y up in GL, so the top-left pixel of the image is GL row height-1).
Mat4 clip_from_part(const OrthoCamera& cam, double range_m, const Eigen::Isometry3d& body_from_part) {
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  const double sx = 2.0 / (cam.width * cam.pixel_m), sy = 2.0 / (cam.height * cam.pixel_m);
  p.block<1, 3>(0, 0) = sx * cam.u.transpose();
  p(0, 3) = -sx * cam.u0 - 1.0;
  p.block<1, 3>(1, 0) = sy * cam.v.transpose();
  p(1, 3) = 1.0 - sy * cam.v0;
  p.block<1, 3>(2, 0) = -(2.0 / range_m) * cam.w.transpose();
  p(2, 3) = 2.0 * cam.depth_m / range_m - 1.0;
  p(3, 3) = 1.0;
  const Eigen::Matrix4d m = p * body_from_part.matrix();
  Mat4 out;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out[static_cast<size_t>(c * 4 + r)] = static_cast<float>(m(r, c));
  return out;
}

Mat4 to_mat4(const Eigen::Isometry3d& x) {
  Mat4 out;
  const Eigen::Matrix4d m = x.matrix();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out[static_cast<size_t>(c * 4 + r)] = static_cast<float>(m(r, c));
  return out;
}

const gl::ThreadContext::Mesh& upload(gl::ThreadContext& tc, const MeshData& mesh) {
  for (const auto& m : tc.meshes)
    if (m.engine_id == mesh.engine_id) return m;
  constexpr size_t kMaxMeshes = 4;  // engines alive at once on one thread (service: a few models)
  if (tc.meshes.size() >= kMaxMeshes) {
    glDeleteBuffers(1, &tc.meshes.front().vbo);
    glDeleteVertexArrays(1, &tc.meshes.front().vao);
    tc.meshes.erase(tc.meshes.begin());
  }
  gl::ThreadContext::Mesh m;
  m.engine_id = mesh.engine_id;
  m.first = mesh.first;
  m.count = mesh.count;
  glGenVertexArrays(1, &m.vao);
  glBindVertexArray(m.vao);
  glGenBuffers(1, &m.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(float)), mesh.vertices.data(),
               GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  gl::check_gl("uploading the model's triangles");
  tc.meshes.push_back(m);
  return tc.meshes.back();
}

// Framebuffer with a depth texture and `n_colour` RGBA32F targets, deleted on scope exit.
struct Target {
  GLuint fbo = 0, depth = 0;
  std::array<GLuint, 2> colour{0, 0};
  int n_colour = 0;
  Target(int w, int h, int n) : n_colour(n) {
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenTextures(1, &depth);
    glBindTexture(GL_TEXTURE_2D, depth);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_DEPTH_COMPONENT32F, w, h);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
    std::array<GLenum, 2> bufs{GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    for (int i = 0; i < n; ++i) {
      glGenTextures(1, &colour[static_cast<size_t>(i)]);
      glBindTexture(GL_TEXTURE_2D, colour[static_cast<size_t>(i)]);
      glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA32F, w, h);
      glFramebufferTexture2D(GL_FRAMEBUFFER, bufs[static_cast<size_t>(i)], GL_TEXTURE_2D, colour[static_cast<size_t>(i)], 0);
    }
    if (n > 0) {
      glDrawBuffers(n, bufs.data());
    } else {
      glDrawBuffer(GL_NONE);
      glReadBuffer(GL_NONE);
    }
    gl::check_gl("creating the framebuffer");
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw ComputeError(ErrorCode::opengl, "the raster framebuffer (" + std::to_string(w) + "×" + std::to_string(h) +
                                       ") is incomplete");
  }
  ~Target() {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    for (int i = 0; i < n_colour; ++i) glDeleteTextures(1, &colour[static_cast<size_t>(i)]);
    glDeleteTextures(1, &depth);
    glDeleteFramebuffers(1, &fbo);
  }
  Target(const Target&) = delete;
  Target& operator=(const Target&) = delete;
};

void check_size(const gl::ThreadContext& tc, const OrthoCamera& cam) {
  if (cam.width < 1 || cam.height < 1 || cam.width > tc.max_renderbuffer_size || cam.height > tc.max_renderbuffer_size)
    throw ComputeError(ErrorCode::opengl, "raster frame " + std::to_string(cam.width) + "×" + std::to_string(cam.height) +
                                     " exceeds the OpenGL limit of " + std::to_string(tc.max_renderbuffer_size) + " px");
}

// Reads `n_channels` floats per pixel and flips the rows to top-down.
void read_top_down(GLenum format, int n_channels, int w, int h, std::vector<float>& out) {
  std::vector<float> rows(static_cast<size_t>(w) * h * n_channels);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, w, h, format, GL_FLOAT, rows.data());
  gl::check_gl("reading back the raster frame");
  out.resize(rows.size());
  const size_t row = static_cast<size_t>(w) * n_channels;
  for (int y = 0; y < h; ++y)
    std::copy_n(rows.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(h - 1 - y) * row), row,
                out.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(y) * row));
}

void draw_parts(GLuint program, const gl::ThreadContext::Mesh& m, const Pose& pose, const OrthoCamera& cam,
                double range_m, bool gbuffer) {
  glUseProgram(program);
  const GLint u_clip = glGetUniformLocation(program, "clip_from_part");
  const GLint u_body = gbuffer ? glGetUniformLocation(program, "body_from_part") : -1;
  const GLint u_part = gbuffer ? glGetUniformLocation(program, "part_id") : -1;
  glBindVertexArray(m.vao);
  for (size_t p = 0; p < m.first.size(); ++p) {
    if (m.count[p] == 0) continue;
    const Mat4 clip = clip_from_part(cam, range_m, pose.body_from_part[p]);
    glUniformMatrix4fv(u_clip, 1, GL_FALSE, clip.data());
    if (gbuffer) {
      const Mat4 body = to_mat4(pose.body_from_part[p]);
      glUniformMatrix4fv(u_body, 1, GL_FALSE, body.data());
      glUniform1f(u_part, static_cast<float>(p));
    }
    glDrawArrays(GL_TRIANGLES, m.first[p], m.count[p]);
  }
  gl::check_gl(gbuffer ? "drawing the G-buffer" : "drawing the shadow map");
}

void begin(const OrthoCamera& cam) {
  glViewport(0, 0, cam.width, cam.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);  // back faces are drawn: they occlude (and absorb) as in the path tracer
  glClearDepth(1.0);
}

}  // namespace

MeshData MeshData::from_model(const Model& model, std::uint64_t engine_id) {
  MeshData d;
  d.engine_id = engine_id;
  for (const Part& part : model.parts) {
    const Mesh& mesh = part.mesh;
    d.first.push_back(static_cast<int>(d.vertices.size() / 6));
    for (const auto& tri : mesh.triangles)
      for (std::uint32_t i : tri) {
        const Eigen::Vector3f& p = mesh.positions[i];
        const Eigen::Vector3f n = mesh.normals.empty() ? Eigen::Vector3f::Zero() : mesh.normals[i].normalized();
        d.vertices.insert(d.vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
      }
    d.count.push_back(static_cast<int>(d.vertices.size() / 6) - d.first.back());
  }
  return d;
}

double depth_range_m(const Model& model, const Pose& pose, const OrthoCamera& cam) {
  double r = 0.0;  // every vertex lies within r of the body origin
  for (size_t p = 0; p < model.parts.size(); ++p) {
    float r2 = 0.0f;
    for (const auto& v : model.parts[p].mesh.positions) r2 = std::max(r2, v.squaredNorm());
    r = std::max(r, pose.body_from_part[p].translation().norm() + std::sqrt(static_cast<double>(r2)));
  }
  return cam.depth_m + 1.01 * r + 1e-3;
}

void depth_pass(const MeshData& mesh, const Pose& pose, const OrthoCamera& cam, double range_m, DepthMap& out) {
  gl::ThreadContext& tc = gl::this_thread_context();
  check_size(tc, cam);
  if (!tc.shadow_program) tc.shadow_program = gl::build_program(kShadowVs, kShadowFs, "shadow");
  const auto& m = upload(tc, mesh);
  Target t(cam.width, cam.height, 0);
  begin(cam);
  glClear(GL_DEPTH_BUFFER_BIT);
  draw_parts(tc.shadow_program, m, pose, cam, range_m, false);
  out.width = cam.width, out.height = cam.height;
  read_top_down(GL_DEPTH_COMPONENT, 1, cam.width, cam.height, out.depth);
}

void gbuffer_pass(const MeshData& mesh, const Pose& pose, const OrthoCamera& cam, double range_m, GBuffer& out) {
  gl::ThreadContext& tc = gl::this_thread_context();
  check_size(tc, cam);
  if (!tc.gbuffer_program) tc.gbuffer_program = gl::build_program(kGbufferVs, kGbufferFs, "gbuffer");
  const auto& m = upload(tc, mesh);
  Target t(cam.width, cam.height, 2);
  begin(cam);
  const float zero[4] = {0, 0, 0, 0};
  glClearBufferfv(GL_COLOR, 0, zero);
  glClearBufferfv(GL_COLOR, 1, zero);
  glClear(GL_DEPTH_BUFFER_BIT);
  draw_parts(tc.gbuffer_program, m, pose, cam, range_m, true);
  out.width = cam.width, out.height = cam.height;
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  read_top_down(GL_RGBA, 4, cam.width, cam.height, out.g0);
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  read_top_down(GL_RGBA, 4, cam.width, cam.height, out.g1);
}

}  // namespace glint::render::raster
