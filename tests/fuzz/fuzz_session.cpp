// A session file (resources/sessions), then its state for the paper robot as the GUI reads it.
#include "fuzz_support.hpp"
#include "tipover/io/session_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tipover;
  const LoadedRobot& robot = fuzz::paperRobot();
  return fuzz::readGuarded([&] {
    const Session session = parseSessionJson(fuzz::text(data, size), "fuzz");
    (void)parseStateJson(robot.model, session.stateJson, "fuzz (state)");
  });
}
