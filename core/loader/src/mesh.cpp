#include "tipover/loader/mesh.hpp"

#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <filesystem>

namespace tipover {

namespace {

// A material other than assimp's stand-in for files that name none (STL, plain OBJ).
bool isRealMaterial(const aiMaterial* material) {
  aiString name;
  material->Get(AI_MATKEY_NAME, name);
  return std::string(name.C_Str()) != AI_DEFAULT_MATERIAL_NAME;
}

Eigen::Vector4f diffuseOf(const aiMaterial* material) {
  aiColor4D color(0.7f, 0.7f, 0.7f, 1.0f);
  material->Get(AI_MATKEY_COLOR_DIFFUSE, color);
  float opacity = 1.0f;
  if (material->Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS && opacity > 0.0f) color.a = opacity;
  return {color.r, color.g, color.b, color.a};
}

// Appends the triangles of `node` and its children, placed by the node transforms.
void appendNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                MeshData& out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  aiMatrix3x3 normalTransform(transform);
  normalTransform.Inverse().Transpose();
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const aiMaterial* material = scene.mMaterials[mesh.mMaterialIndex];
    const Eigen::Vector4f color = diffuseOf(material);
    if (isRealMaterial(material)) out.hasMaterialColor = true;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      for (unsigned k = 0; k < 3; ++k) {
        const unsigned v = face.mIndices[k];
        const aiVector3D p = transform * mesh.mVertices[v];
        aiVector3D normal =
            mesh.HasNormals() ? normalTransform * mesh.mNormals[v] : aiVector3D(0, 0, 1);
        normal.Normalize();
        out.vertices.insert(out.vertices.end(), {p.x, p.y, p.z, normal.x, normal.y, normal.z,
                                                 color[0], color[1], color[2], color[3]});
        const Eigen::Vector3f point(p.x, p.y, p.z);
        out.boundsMin = out.boundsMin.cwiseMin(point);
        out.boundsMax = out.boundsMax.cwiseMax(point);
      }
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    appendNode(scene, *node.mChildren[c], transform, out);
}

}  // namespace

std::optional<MeshData> readMesh(const std::string& path, std::string& problem) {
  if (!std::filesystem::is_regular_file(path)) {
    problem = path + " is not a readable file";
    return std::nullopt;
  }
  Assimp::Importer importer;
  // COLLADA's up axis is ignored: the vertices are read as they stand, as ROS tools do.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // No aiProcess_ValidateDataStructure: some published files (ur10's upperarm.dae) repeat
  // camera names, which it rejects although the geometry is fine.
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_GenNormals);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    problem = std::string("cannot be read: ") + importer.GetErrorString();
    return std::nullopt;
  }
  MeshData data;
  data.boundsMin = Eigen::Vector3f::Constant(1e9f);
  data.boundsMax = Eigen::Vector3f::Constant(-1e9f);
  appendNode(*scene, *scene->mRootNode, aiMatrix4x4(), data);
  if (data.vertices.empty()) {
    problem = "holds no triangles";
    return std::nullopt;
  }
  return data;
}

}  // namespace tipover
