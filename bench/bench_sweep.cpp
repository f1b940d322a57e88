// Timings of stability maps on the paper robot, 100 × 100 cells, on 1 thread and on every
// hardware thread (Arg: the workers; 0 = one per hardware thread): payload × slope, a full
// evaluation per cell; and the workspace map, the tool over a horizontal plane through the
// position IK per cell, from q0 with 10 kg.
#include <benchmark/benchmark.h>

#include <numbers>
#include <thread>

#include "support/paper_robot.hpp"
#include "tipover/core/sweep.hpp"

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

std::vector<double> range(double from, double to, int count) {
  std::vector<double> values(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k)
    values[static_cast<std::size_t>(k)] = from + (to - from) * k / (count - 1);
  return values;
}

tipover::State q0(const tipover::Model& model) {
  tipover::State state = tipover::makeState(model);
  state.q << 15.0 * kDegree, 90.0 * kDegree, model.joints()[2].lowerLimit, 0.0, 30.0 * kDegree, 0.0;
  state.platform.velocity.x() = 0.2;
  return state;
}

void runMap(benchmark::State& bench, const tipover::SweepSpec& spec) {
  const tipover::Model& model = tipover::test_support::paperRobot();
  tipover::SweepResult result =
      tipover::makeSweepResult(model.jointCount(), false, 0, tipover::cellCount(spec));
  const int workers = static_cast<int>(bench.range(0));
  for (auto _ : bench) {
    benchmark::DoNotOptimize(
        tipover::runSweep(model, tipover::test_support::paperParameters(), spec, workers, result));
    benchmark::ClobberMemory();
  }
  bench.counters["workers"] = tipover::workerCount(workers, result.count);
  bench.counters["per_cell_ns"] = benchmark::Counter(
      static_cast<double>(result.count),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Map100x100PayloadSlope(benchmark::State& bench) {
  tipover::SweepSpec spec;
  spec.base = q0(tipover::test_support::paperRobot());
  spec.axes = {{tipover::SweepParameter::PayloadMass, -1, range(0.0, 30.0, 100)},
               {tipover::SweepParameter::Slope, -1, range(0.0, 40.0 * kDegree, 100)}};
  runMap(bench, spec);
}
BENCHMARK(BM_Map100x100PayloadSlope)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_WorkspaceMap100x100(benchmark::State& bench) {
  tipover::SweepSpec spec;
  spec.base = q0(tipover::test_support::paperRobot());
  spec.base.payload.mass = 10.0;
  spec.axes = {{tipover::SweepParameter::ToolX, -1, range(-0.6, 0.9, 100)},
               {tipover::SweepParameter::ToolY, -1, range(-0.75, 0.75, 100)}};
  runMap(bench, spec);
}
BENCHMARK(BM_WorkspaceMap100x100)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
