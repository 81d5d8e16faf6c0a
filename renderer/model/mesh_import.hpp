#pragma once
// Reads one part's mesh file (glTF 2.0, OBJ, or anything assimp reads) into a welded triangle
// mesh with a group name per triangle. Groups are the mesh file's material names (OBJ
// `usemtl`, glTF material name); model.json maps them to Glint materials.
#include <string>
#include <vector>

#include "renderer/model/model.hpp"

namespace glint::render {

/// Deepest node hierarchy a mesh file may have (docs/limits.md).
inline constexpr std::size_t kMaxMeshNodeDepth = 1000;

struct ImportedMesh {
  Mesh mesh;                         ///< material_of_triangle holds indices into `groups`
  std::vector<std::string> groups;   ///< group names in order of first appearance
};

/// Throws InputError (where = `where`) if the file is missing or unreadable. With
/// `with_normals` the file's vertex normals become Mesh::normals (vertices then weld by
/// position and normal); a file without normals is then an error.
ImportedMesh import_mesh(const std::string& path, const std::string& where, bool with_normals = false);

}  // namespace glint::render
