// A whole paper case in closed loop: case 3 (v_x = 0.1 m/s, arm at q0) for 2 s at 1 kHz, with
// the avoidance adjusting the arm (scheme 2) and with arm and platform (scheme 3, case 4).
#include <benchmark/benchmark.h>

#include "support/paper_robot.hpp"
#include "tipover/core/paper_cases.hpp"
#include "tipover/core/simulate.hpp"

namespace {

void simulateCase(benchmark::State& bench, int caseNumber, tipover::AvoidanceScheme scheme) {
  const tipover::Model& model = tipover::test_support::paperRobot();
  const tipover::Scenario scenario =
      tipover::paperCase(model, tipover::test_support::paperParameters(), caseNumber, scheme);
  for (auto _ : bench) {
    const tipover::Simulation simulation = tipover::simulate(model, scenario);
    benchmark::DoNotOptimize(simulation.summary.rmsSqrtSigma);
  }
  bench.counters["steps"] = 2000;
}

void BM_SimulateCase3(benchmark::State& bench) {
  simulateCase(bench, 3, tipover::AvoidanceScheme::ArmAdjustment);
}
BENCHMARK(BM_SimulateCase3)->Unit(benchmark::kMillisecond);

void BM_SimulateCase4Scheme3(benchmark::State& bench) {
  simulateCase(bench, 4, tipover::AvoidanceScheme::ArmAndPlatform);
}
BENCHMARK(BM_SimulateCase4Scheme3)->Unit(benchmark::kMillisecond);

void BM_SimulateCase2Scheme1(benchmark::State& bench) {
  simulateCase(bench, 2, tipover::AvoidanceScheme::None);
}
BENCHMARK(BM_SimulateCase2Scheme1)->Unit(benchmark::kMillisecond);

}  // namespace
