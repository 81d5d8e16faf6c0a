#include "renderer/model/mesh_import.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <array>
#include <filesystem>
#include <map>

#include "dynamics/core/error.hpp"

namespace glint::render {

namespace {

using WeldKey = std::array<float, 6>;  // position, and normal (zeros without normals)

void add_node(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, ImportedMesh& out,
              std::map<WeldKey, std::uint32_t>& weld, std::map<std::string, std::uint16_t>& group_index,
              bool with_normals, const std::string& where) {
  const aiMatrix4x4 world = parent * node.mTransformation;
  aiMatrix3x3 normal_matrix(world);
  normal_matrix.Inverse().Transpose();
  for (unsigned mi = 0; mi < node.mNumMeshes; ++mi) {
    const aiMesh& m = *scene.mMeshes[node.mMeshes[mi]];
    aiString mat_name;
    std::string group = "default";
    if (m.mMaterialIndex < scene.mNumMaterials &&
        scene.mMaterials[m.mMaterialIndex]->Get(AI_MATKEY_NAME, mat_name) == AI_SUCCESS && mat_name.length > 0)
      group = mat_name.C_Str();
    auto [git, inserted] = group_index.emplace(group, static_cast<std::uint16_t>(out.groups.size()));
    if (inserted) out.groups.push_back(group);
    if (with_normals && !m.HasNormals())
      throw InputError(ErrorCode::invalid_mesh, where, "\"file_normals\" is set but mesh group '" + group + "' has no vertex normals");
    // Weld by exact position (and normal) so faces of different groups share vertices.
    std::vector<std::uint32_t> remap(m.mNumVertices);
    for (unsigned v = 0; v < m.mNumVertices; ++v) {
      aiVector3D p = world * m.mVertices[v];
      aiVector3D n(0, 0, 0);
      if (with_normals) {
        n = normal_matrix * m.mNormals[v];
        if (!(n.Length() > 0.5f))
          throw InputError(ErrorCode::invalid_mesh, where, "vertex normal of length " + std::to_string(n.Length()) + " in group '" + group + "'");
        n.Normalize();
      }
      WeldKey key{p.x, p.y, p.z, n.x, n.y, n.z};
      auto [it, fresh] = weld.emplace(key, static_cast<std::uint32_t>(out.mesh.positions.size()));
      if (fresh) {
        out.mesh.positions.emplace_back(p.x, p.y, p.z);
        if (with_normals) out.mesh.normals.emplace_back(n.x, n.y, n.z);
      }
      remap[v] = it->second;
    }
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points/lines carry no surface
      out.mesh.triangles.push_back({remap[face.mIndices[0]], remap[face.mIndices[1]], remap[face.mIndices[2]]});
      out.mesh.material_of_triangle.push_back(git->second);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    add_node(scene, *node.mChildren[c], world, out, weld, group_index, with_normals, where);
}

}  // namespace

ImportedMesh import_mesh(const std::string& path, const std::string& where, bool with_normals) {
  if (!std::filesystem::is_regular_file(path))
    throw InputError(ErrorCode::file_not_found, where, "mesh file not found: " + path);
  Assimp::Importer importer;
  // No FindDegenerates/JoinIdenticalVertices: degenerate triangles must reach our own check.
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw InputError(ErrorCode::invalid_mesh, where, "cannot read mesh " + path + ": " + importer.GetErrorString());
  ImportedMesh out;
  std::map<WeldKey, std::uint32_t> weld;
  std::map<std::string, std::uint16_t> group_index;
  add_node(*scene, *scene->mRootNode, aiMatrix4x4(), out, weld, group_index, with_normals, where);
  if (out.mesh.triangles.empty()) throw InputError(ErrorCode::invalid_mesh, where, "mesh has no triangles: " + path);
  return out;
}

}  // namespace glint::render
