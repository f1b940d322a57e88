// Triangle meshes for drawing, read through assimp (STL, COLLADA, OBJ, ...) and kept once per
// file. assimp stays inside the .cpp. A file that cannot be read yields no mesh and one entry
// in problems(), however often it is asked for: the scene then draws a placeholder box.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace tipover::studio {

struct MeshData {
  // Interleaved triangles, 10 floats a vertex: position (m, the file's frame with its unit
  // scale applied), normal, colour (the file's material diffuse colour; see hasMaterialColor).
  std::vector<float> vertices;
  bool hasMaterialColor = false;  // false: the file names no material, the URDF's colour is used
  Eigen::Vector3f boundsMin = Eigen::Vector3f::Zero();
  Eigen::Vector3f boundsMax = Eigen::Vector3f::Zero();

  static constexpr int kFloatsPerVertex = 10;
  [[nodiscard]] int vertexCount() const { return static_cast<int>(vertices.size()) / kFloatsPerVertex; }
};

class MeshLibrary {
 public:
  // The index of the mesh in `path`, read on first use; −1 when `path` is empty or the file
  // cannot be read (recorded in problems() once, naming `uri`, as the URDF writes it).
  int load(const std::string& path, const std::string& uri);

  [[nodiscard]] const MeshData& mesh(int index) const { return meshes_[index]; }
  [[nodiscard]] int size() const { return static_cast<int>(meshes_.size()); }
  // One line per mesh that could not be used: "<uri>: <problem>".
  [[nodiscard]] const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<MeshData> meshes_;
  std::map<std::string, int> indexOfPath_;  // −1 for a failed file
  std::vector<std::string> problems_;
};

}  // namespace tipover::studio
