#include "fuzz_support.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace tipover::fuzz {

const LoadedRobot& paperRobot() {
  static const LoadedRobot robot = [] {
    LoadOptions options;
    options.urdfPath = builtinModelUrdf("paper-wmm");
    if (options.urdfPath.empty()) throw std::runtime_error("the paper-wmm model is not found");
    return loadRobot(options);
  }();
  return robot;
}

std::string writeScratchFile(const std::string& name, const std::string& bytes) {
  namespace fs = std::filesystem;
  static const fs::path folder = [] {
    fs::path path = fs::temp_directory_path() / ("tipover-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(path);
    return path;
  }();
  const fs::path path = folder / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
  out.close();
  if (!out) throw std::runtime_error("cannot write the scratch file " + path.string());
  return path.string();
}

}  // namespace tipover::fuzz
