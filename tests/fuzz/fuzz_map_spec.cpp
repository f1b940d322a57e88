// A map spec (docs/map-spec.md) for the paper robot; the map itself is not computed.
#include "fuzz_support.hpp"
#include "tipover/io/map_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tipover;
  const LoadedRobot& robot = fuzz::paperRobot();
  return fuzz::readGuarded([&] {
    (void)parseMapSpec(robot.model, robot.parameters, "paper-wmm", fuzz::text(data, size), "fuzz");
  });
}
