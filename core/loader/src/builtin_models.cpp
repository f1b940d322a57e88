// The models shipped with Tipover Studio: models/<name>/<name>.urdf.
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "tipover/loader/loader.hpp"

namespace tipover {
namespace {

namespace fs = std::filesystem;

// Folders holding the built-in models, first match wins.
std::vector<fs::path> modelFolders() {
  std::vector<fs::path> folders;
  if (const char* fromEnvironment = std::getenv("TIPOVER_MODELS_DIR");
      fromEnvironment && *fromEnvironment) {
    folders.emplace_back(fromEnvironment);
  }
  folders.emplace_back(TIPOVER_MODELS_SOURCE_DIR);
  folders.emplace_back(TIPOVER_MODELS_INSTALL_DIR);
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (!error)
    folders.push_back(executable.parent_path() / ".." / "share" / "tipover-studio" / "models");
  return folders;
}

}  // namespace

std::string builtinModelUrdf(const std::string& name) {
  // A plain folder name, never a path.
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos) return {};
  for (const fs::path& folder : modelFolders()) {
    const fs::path urdf = folder / name / (name + ".urdf");
    std::error_code error;
    if (fs::is_regular_file(urdf, error)) return urdf.lexically_normal().string();
  }
  return {};
}

}  // namespace tipover
