// Triangle meshes read through assimp (STL, COLLADA, OBJ, ...): the one mesh reader, used by
// the loader to size a base plate and by the renderer's mesh library to draw. assimp stays
// inside the .cpp.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace tipover {

struct MeshData {
  // Interleaved triangles, 10 floats a vertex: position (m, the file's frame with its unit
  // scale applied), normal, colour (the file's material diffuse colour; see hasMaterialColor).
  std::vector<float> vertices;
  bool hasMaterialColor = false;  // false: the file names no material, the URDF's colour is used
  Eigen::Vector3f boundsMin = Eigen::Vector3f::Zero();
  Eigen::Vector3f boundsMax = Eigen::Vector3f::Zero();

  static constexpr int kFloatsPerVertex = 10;
  [[nodiscard]] int vertexCount() const {
    return static_cast<int>(vertices.size()) / kFloatsPerVertex;
  }
};

// The triangles of the mesh file at `path`; nothing when it cannot be used, with the problem
// in `problem` ("cannot be read: ...", "holds no triangles", "... is not a readable file").
[[nodiscard]] std::optional<MeshData> readMesh(const std::string& path, std::string& problem);

}  // namespace tipover
