// Triangle meshes for drawing, read with the loader's readMesh (STL, COLLADA, OBJ, ...) and
// kept once per file. A file that cannot be read yields no mesh and one entry
// in problems(), however often it is asked for: the scene then draws a placeholder box.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "tipover/loader/mesh.hpp"

namespace tipover::studio {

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
