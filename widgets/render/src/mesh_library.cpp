#include "tipover/render/mesh_library.hpp"

namespace tipover::studio {

int MeshLibrary::load(const std::string& path, const std::string& uri) {
  const std::string key = path.empty() ? "uri:" + uri : path;
  if (const auto found = indexOfPath_.find(key); found != indexOfPath_.end()) return found->second;

  auto fail = [&](const std::string& problem) {
    problems_.push_back(uri + ": " + problem + " (drawn as a placeholder box)");
    indexOfPath_[key] = -1;
    return -1;
  };
  if (path.empty()) return fail("file not found");
  std::string problem;
  std::optional<MeshData> data = readMesh(path, problem);
  if (!data) return fail(problem);

  meshes_.push_back(std::move(*data));
  const int index = size() - 1;
  indexOfPath_[key] = index;
  return index;
}

}  // namespace tipover::studio
