#include "renderer/scene/scene.hpp"

#include <algorithm>
#include <atomic>
#include <string>

#include "dynamics/core/error.hpp"

namespace glint::render {

namespace {
std::atomic<std::ptrdiff_t> g_embree_bytes{0};

bool memory_monitor(void*, ssize_t bytes, bool) {
  g_embree_bytes += bytes;
  return true;
}
}  // namespace

SceneModel::SceneModel(const Model& model) : device_(make_embree_device()) {
  rtcSetDeviceMemoryMonitorFunction(device_.get(), memory_monitor, nullptr);
  const std::ptrdiff_t before = g_embree_bytes.load();
  parts_.reserve(model.parts.size());
  for (size_t p = 0; p < model.parts.size(); ++p) {
    const Part& part = model.parts[p];
    const Mesh& mesh = part.mesh;
    const std::string where = "model '" + model.name + "' part '" + part.name + "'";
    if (mesh.material_of_triangle.size() != mesh.triangles.size())
      throw InputError(ErrorCode::invalid_model, where, "needs one material index per triangle");
    PartBVH bvh;
    bvh.vertices = mesh.positions;
    for (const auto& v : mesh.positions) bvh.radius_m = std::max(bvh.radius_m, static_cast<double>(v.norm()));
    if (!mesh.normals.empty()) {
      if (mesh.normals.size() != mesh.positions.size())
        throw InputError(ErrorCode::invalid_model, where, "has " + std::to_string(mesh.normals.size()) + " normals for " +
                                                     std::to_string(mesh.positions.size()) + " vertices");
      bvh.normals = mesh.normals;
      for (auto& n : bvh.normals) {
        if (!(n.norm() > 0.0f)) throw InputError(ErrorCode::invalid_model, where, "has a zero vertex normal");
        n.normalize();
      }
      bvh.indices = mesh.triangles;
    }
    bvh.triangles.resize(mesh.triangles.size());
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      const auto& tri = mesh.triangles[t];
      for (auto i : tri)
        if (i >= mesh.positions.size())
          throw InputError(ErrorCode::invalid_model, where, "triangle " + std::to_string(t) + " refers to missing vertex " +
                                                       std::to_string(i));
      if (mesh.material_of_triangle[t] >= model.materials.size())
        throw InputError(ErrorCode::invalid_model, where, "triangle " + std::to_string(t) + " has material index " +
                                                     std::to_string(mesh.material_of_triangle[t]) + " out of range");
      const Eigen::Vector3f n = (mesh.positions[tri[1]] - mesh.positions[tri[0]])
                                    .cross(mesh.positions[tri[2]] - mesh.positions[tri[0]]);
      if (!(n.norm() > 0.0f))
        throw InputError(ErrorCode::invalid_model, where, "triangle " + std::to_string(t) + " has zero area");
      bvh.triangles[t] = {n.normalized(), mesh.material_of_triangle[t]};
    }
    bvh.scene = SceneHandle(rtcNewScene(device_.get()));
    rtcSetSceneBuildQuality(bvh.scene.get(), RTC_BUILD_QUALITY_HIGH);
    GeometryHandle geom(rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_TRIANGLE));
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom.get(), RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), mesh.positions.size()));
    for (size_t i = 0; i < mesh.positions.size(); ++i)
      for (int k = 0; k < 3; ++k) v[3 * i + k] = mesh.positions[i][k];
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom.get(), RTC_BUFFER_TYPE_INDEX, 0,
                                                               RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                                               mesh.triangles.size()));
    for (size_t t = 0; t < mesh.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) idx[3 * t + k] = mesh.triangles[t][k];
    rtcCommitGeometry(geom.get());
    rtcAttachGeometry(bvh.scene.get(), geom.get());
    rtcCommitScene(bvh.scene.get());
    check_embree(device_.get(), ("building the BVH of " + where).c_str());
    memory_bytes_ += bvh.triangles.size() * sizeof(TriangleInfo) + (bvh.vertices.size() + bvh.normals.size()) * sizeof(Eigen::Vector3f) +
                     bvh.indices.size() * sizeof(bvh.indices[0]);
    parts_.push_back(std::move(bvh));
  }
  memory_bytes_ += static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, g_embree_bytes.load() - before));
}

PosedScene SceneModel::pose(const Pose& pose) const {
  if (pose.body_from_part.size() != parts_.size())
    throw InternalError("SceneModel::pose: the pose has " + std::to_string(pose.body_from_part.size()) +
                                                 " part transforms, the model has " + std::to_string(parts_.size()));
  PosedScene ps;
  ps.body_from_part_ = pose.body_from_part;
  ps.rotation_.reserve(parts_.size());
  ps.scene_ = SceneHandle(rtcNewScene(device_.get()));
  rtcSetSceneBuildQuality(ps.scene_.get(), RTC_BUILD_QUALITY_LOW);
  for (size_t p = 0; p < parts_.size(); ++p) {
    const Eigen::Isometry3d& x = pose.body_from_part[p];
    ps.rotation_.push_back(x.linear());
    GeometryHandle inst(rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_INSTANCE));
    rtcSetGeometryInstancedScene(inst.get(), parts_[p].scene.get());
    float m[12];  // 3x4 column major
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 3; ++r) m[c * 3 + r] = static_cast<float>(x.matrix()(r, c));
    rtcSetGeometryTransform(inst.get(), 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, m);
    rtcCommitGeometry(inst.get());
    rtcAttachGeometryByID(ps.scene_.get(), inst.get(), static_cast<unsigned>(p));
  }
  rtcCommitScene(ps.scene_.get());
  check_embree(device_.get(), "building the instance scene");
  return ps;
}

}  // namespace glint::render
