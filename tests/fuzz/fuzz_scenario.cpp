// A scenario (docs/scenario-format.md): its robot key, then the rest for the paper robot.
#include "fuzz_support.hpp"
#include "tipover/io/scenario_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tipover;
  const LoadedRobot& robot = fuzz::paperRobot();
  const std::string text = fuzz::text(data, size);
  return fuzz::readGuarded([&] {
    (void)parseScenarioRobot(text, "fuzz");
    (void)parseScenarioJson(robot.model, robot.parameters, text, "fuzz");
  });
}
