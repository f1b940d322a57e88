// Timing of every margin of one state on the paper robot (computeMargins): payload, tool
// force, platform acceleration both ways along x and y, yaw rate and turning radius both
// ways, the slope at the current heading, the 72-heading slope curve and the worst heading.
// The state is the README's worked example: q0, 5° slope uphill at 0.2 m/s, accelerating
// at 0.1 m/s², the tool pushed back by 30 N.
#include <benchmark/benchmark.h>

#include <numbers>

#include "support/paper_robot.hpp"
#include "tipover/core/margins.hpp"
#include "tipover/core/state.hpp"

namespace {

// models/paper-wmm/states/slope5-uphill-pushing.json, the README's example.
tipover::State workedExample(const tipover::Model& model) {
  constexpr double kDegree = std::numbers::pi / 180.0;
  tipover::State state = tipover::makeState(model);
  state.q << 15.0 * kDegree, 90.0 * kDegree, model.joints()[2].lowerLimit, 0.0, 30.0 * kDegree, 0.0;
  state.platform.velocity.x() = 0.2;
  state.platform.acceleration.x() = 0.1;
  state.slope = 5.0 * kDegree;
  state.toolWrench[0] = -30.0;
  return state;
}

void BM_Margins(benchmark::State& bench) {
  const tipover::Model& model = tipover::test_support::paperRobot();
  const tipover::State state = workedExample(model);
  const tipover::MarginOptions options;
  tipover::MarginWorkspace ws = tipover::makeMarginWorkspace(model, options);
  for (auto _ : bench) {
    benchmark::DoNotOptimize(&tipover::computeMargins(
        model, tipover::test_support::paperParameters(), state, options, ws));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Margins);

}  // namespace
