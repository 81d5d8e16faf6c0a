#include "renderer/model/mesh_import.hpp"

#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <map>

#include "dynamics/core/error.hpp"
#include "dynamics/util/input_file.hpp"

namespace glint::render {

namespace {

namespace fs = std::filesystem;

// Every file assimp opens while reading a mesh (glTF buffers and images, OBJ mtllib, ...) must
// be a regular file inside the mesh's folder: a model may not reach ../../etc/passwd (issue
// #11, item 23; this matters once the HTTP service loads user models).
class ConfinedIOSystem : public Assimp::DefaultIOSystem {
 public:
  explicit ConfinedIOSystem(fs::path root) : root_(std::move(root)) {}
  bool Exists(const char* file) const override {
    if (!allowed(file)) {
      if (refused_.empty()) refused_ = file;
      return false;
    }
    return DefaultIOSystem::Exists(file);
  }
  Assimp::IOStream* Open(const char* file, const char* mode = "rb") override {
    if (!allowed(file)) {
      if (refused_.empty()) refused_ = file;
      return nullptr;
    }
    return DefaultIOSystem::Open(file, mode);
  }
  const std::string& refused() const { return refused_; }

 private:
  bool allowed(const char* file) const {
    std::error_code ec;
    const fs::path p = fs::weakly_canonical(fs::absolute(file, ec), ec);
    if (ec) return false;
    auto r = root_.begin();
    auto q = p.begin();
    for (; r != root_.end(); ++r, ++q)
      if (q == p.end() || *r != *q) return false;
    if (fs::exists(p, ec) && !fs::is_regular_file(p, ec)) return false;
    return true;
  }
  fs::path root_;
  mutable std::string refused_;
};

using WeldKey = std::array<float, 6>;  // position, and normal (zeros without normals)

void add_node_meshes(const aiScene& scene, const aiNode& node, const aiMatrix4x4& world, ImportedMesh& out,
                     std::map<WeldKey, std::uint32_t>& weld, std::map<std::string, std::uint16_t>& group_index,
                     bool with_normals, const std::string& where) {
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
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw InputError(ErrorCode::invalid_mesh, where, "vertex " + std::to_string(v) + " of group '" + group +
                                                    "' has a non-finite coordinate (NaN or infinity)");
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
}

// Depth-first over the node tree with an explicit stack (a 10,000-deep glTF node chain
// overflowed the call stack when this recursed; issue #11, item 3). Order is the recursive one.
void add_nodes(const aiScene& scene, ImportedMesh& out, bool with_normals, const std::string& where) {
  std::map<WeldKey, std::uint32_t> weld;
  std::map<std::string, std::uint16_t> group_index;
  struct Pending {
    const aiNode* node;
    aiMatrix4x4 parent;
    std::size_t depth;
  };
  std::vector<Pending> stack{{scene.mRootNode, aiMatrix4x4(), 0}};
  while (!stack.empty()) {
    Pending p = stack.back();
    stack.pop_back();
    if (p.depth > kMaxMeshNodeDepth)
      throw InputError(ErrorCode::invalid_mesh, where, "node hierarchy deeper than " + std::to_string(kMaxMeshNodeDepth) + " levels");
    const aiMatrix4x4 world = p.parent * p.node->mTransformation;
    add_node_meshes(scene, *p.node, world, out, weld, group_index, with_normals, where);
    for (unsigned c = p.node->mNumChildren; c-- > 0;) stack.push_back({p.node->mChildren[c], world, p.depth + 1});
  }
}

}  // namespace

ImportedMesh import_mesh(const std::string& path, const std::string& where, bool with_normals) {
  check_input_file(path, where, "mesh file", kMaxBinaryFileBytes);
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(fs::absolute(path, ec).parent_path(), ec);
  Assimp::Importer importer;
  auto* io = new ConfinedIOSystem(root);  // owned by the importer
  importer.SetIOHandler(io);
  // No FindDegenerates/JoinIdenticalVertices: degenerate triangles must reach our own check.
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate);
  if (!io->refused().empty())
    throw InputError(ErrorCode::path_outside_model, where, "mesh " + printable(path) + " refers to '" + printable(io->refused()) +
                                                      "', which is not a regular file inside the mesh's folder");
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw InputError(ErrorCode::invalid_mesh, where, "cannot read mesh " + printable(path) + ": " + printable(importer.GetErrorString()));
  ImportedMesh out;
  add_nodes(*scene, out, with_normals, where);
  if (out.mesh.triangles.empty()) throw InputError(ErrorCode::invalid_mesh, where, "mesh has no triangles: " + path);
  return out;
}

}  // namespace glint::render
