// The built-in paper robot (models/paper-wmm), loaded once per program. It is part of the
// repository: a test that needs it fails, never skips, when it is missing.
#pragma once

#include <stdexcept>

#include "tipover/loader/loader.hpp"

namespace tipover::test_support {

inline const LoadedRobot& loadedPaperRobot() {
  static const LoadedRobot robot = [] {
    LoadOptions options;
    options.urdfPath = builtinModelUrdf("paper-wmm");
    if (options.urdfPath.empty())
      throw std::runtime_error("the in-repo model models/paper-wmm is missing");
    return loadRobot(options);
  }();
  return robot;
}

inline const Model& paperRobot() { return loadedPaperRobot().model; }
// Its profile's parameters (margins, gains, limits, terrain).
inline const Parameters& paperParameters() { return loadedPaperRobot().parameters; }

}  // namespace tipover::test_support
