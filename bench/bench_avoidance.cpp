// Timing of one avoidance step on the paper robot: σ's gradients over the six joints and the
// platform velocity, Algorithm 1's decision, the limited Eq. 36 step and the re-evaluation one
// period ahead and its check against doing nothing (suggestAvoidance), alone and with a
// 0.2 s horizon, at q0 driving at 0.1 m/s, inside the TOM_2–TOM_1 band.
#include <benchmark/benchmark.h>

#include <numbers>

#include "support/paper_robot.hpp"
#include "tipover/core/avoidance.hpp"
#include "tipover/core/state.hpp"

namespace {

// The suggestion with its check over `horizon` seconds (0: the one period).
void suggestionWithHorizon(benchmark::State& bench, double horizon) {
  const tipover::Model& model = tipover::test_support::paperRobot();

  constexpr double pi = std::numbers::pi;
  tipover::State state = tipover::makeState(model);
  state.q << pi / 12, pi / 2, model.joints()[2].lowerLimit, 0.0, pi / 6, 0.0;  // q0 (Section V.A)
  state.platform.velocity.x() = 0.1;

  tipover::AvoidanceWorkspace ws = tipover::makeAvoidanceWorkspace(model);
  tipover::Parameters parameters = tipover::test_support::paperParameters();
  parameters.horizon = horizon;
  if (tipover::suggestAvoidance(model, parameters, state, ws).status !=
      tipover::TipOverStatus::Avoiding) {
    bench.SkipWithError("the benchmark state is not inside the avoidance band");
    return;
  }
  for (auto _ : bench) {
    const tipover::Suggestion& suggestion = tipover::suggestAvoidance(model, parameters, state, ws);
    benchmark::DoNotOptimize(&suggestion);
    benchmark::ClobberMemory();
  }
}

void BM_AvoidanceStep(benchmark::State& bench) { suggestionWithHorizon(bench, 0.0); }
BENCHMARK(BM_AvoidanceStep);

void BM_AvoidanceHorizon200ms(benchmark::State& bench) { suggestionWithHorizon(bench, 0.2); }
BENCHMARK(BM_AvoidanceHorizon200ms);

}  // namespace
