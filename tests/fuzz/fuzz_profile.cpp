// A robot profile (docs/profile-format.md) for the paper robot's URDF.
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tipover;
  static const std::string urdf = builtinModelUrdf("paper-wmm");
  return fuzz::readGuarded([&] {
    LoadOptions options;
    options.urdfPath = urdf;
    options.profilePath = fuzz::writeScratchFile("robot.profile.json", fuzz::text(data, size));
    (void)loadRobot(options);
  });
}
