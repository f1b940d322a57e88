// Where a mesh URI of a URDF points on disk.
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "loader_internal.hpp"

namespace tipover::detail {
namespace {

namespace fs = std::filesystem;

bool startsWith(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

std::string existingFile(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error) ? path.lexically_normal().string() : std::string();
}

// package:// roots: the caller's, then ROS_PACKAGE_PATH, then the URDF's folder and its ancestors.
std::vector<fs::path> packageRoots(const fs::path& urdfFolder,
                                   const std::vector<std::string>& packagePaths) {
  std::vector<fs::path> roots(packagePaths.begin(), packagePaths.end());
  if (const char* rosPackagePath = std::getenv("ROS_PACKAGE_PATH")) {
    std::istringstream entries(rosPackagePath);
    for (std::string entry; std::getline(entries, entry, ':');) {
      if (!entry.empty()) roots.emplace_back(entry);
    }
  }
  for (fs::path folder = urdfFolder; !folder.empty(); folder = folder.parent_path()) {
    roots.push_back(folder);
    if (folder == folder.parent_path()) break;
  }
  return roots;
}

}  // namespace

std::string packageUriProblem(const std::string& uri) {
  const std::string packageScheme = "package://";
  if (!startsWith(uri, packageScheme)) return {};
  const fs::path packageAndRest(uri.substr(packageScheme.size()));
  const fs::path package = packageAndRest.empty() ? fs::path() : *packageAndRest.begin();
  if (package.empty() || package == "." || package == ".." || packageAndRest.is_absolute())
    return "names no package folder";
  const fs::path normal = packageAndRest.lexically_normal();
  if (*normal.begin() != package) return "leads outside its package folder ('..')";
  return {};
}

std::string resolveMeshPath(const std::string& uri, const std::string& urdfPath,
                            const std::vector<std::string>& packagePaths) {
  const fs::path urdfFolder = fs::absolute(fs::path(urdfPath)).parent_path();
  const std::string packageScheme = "package://";
  const std::string fileScheme = "file://";

  // package://PKG/rest: PKG/rest under one of the roots.
  if (startsWith(uri, packageScheme)) {
    const std::string packageAndRest = uri.substr(packageScheme.size());
    for (const fs::path& root : packageRoots(urdfFolder, packagePaths)) {
      if (std::string found = existingFile(root / packageAndRest); !found.empty()) return found;
    }
    return {};
  }

  // file:///absolute or a plain path, relative ones to the URDF's folder.
  const fs::path path =
      startsWith(uri, fileScheme) ? fs::path(uri.substr(fileScheme.size())) : fs::path(uri);
  return existingFile(path.is_absolute() ? path : urdfFolder / path);
}

}  // namespace tipover::detail
