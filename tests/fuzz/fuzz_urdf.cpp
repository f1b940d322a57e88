// A URDF becoming a model, detected without a profile (as `tipover eval --model FILE` does).
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tipover;
  return fuzz::readGuarded([&] {
    LoadOptions options;
    options.urdfPath = fuzz::writeScratchFile("robot.urdf", fuzz::text(data, size));
    (void)loadRobot(options);
  });
}
