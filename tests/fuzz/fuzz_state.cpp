// A state file (docs/state-format.md) for the paper robot.
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tipover;
  const LoadedRobot& robot = fuzz::paperRobot();
  return fuzz::readGuarded(
      [&] { (void)parseStateJson(robot.model, fuzz::text(data, size), "fuzz"); });
}
