// Stability maps against the evaluation itself: every cell's numbers equal evaluate() of the
// cell's state built here by hand from the base state; a tool map's joint positions put the
// tool on its target (by the poses, computed apart) within the limits; the map computed in
// shards and on several threads equals the map computed at once, number for number; a cell
// allocates nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "support/allocation_counter.hpp"
#include "support/paper_robot.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/core/sweep.hpp"

namespace tipover {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

State q0State(const Model& model) {
  State state = makeState(model);
  state.q << kDegree * 15, kDegree * 90, -2.0943951023931953, 0.0, kDegree * 30, 0.0;
  state.platform.velocity = Vec3(0.2, 0.0, 0.1);
  return state;
}

SweepAxis axis(SweepParameter parameter, std::vector<double> values, int joint = -1) {
  return {parameter, joint, std::move(values)};
}

void expectCellIsEvaluation(const Model& model, const SweepResult& result, long cell,
                            const State& state) {
  Workspace ws = makeWorkspace(model);
  const Report& report = evaluate(model, test_support::paperParameters(), state, ws);
  const auto c = static_cast<std::size_t>(cell - result.first);
  ASSERT_EQ(result.reached[c], 1) << "cell " << cell;
  EXPECT_EQ(result.tomMax[c], report.tomMax) << "cell " << cell;
  EXPECT_EQ(result.tomMaxAxis[c], report.tomMaxAxis) << "cell " << cell;
  EXPECT_EQ(result.status[c], report.status) << "cell " << cell;
  EXPECT_EQ(result.sigma[c], report.sigma) << "cell " << cell;
}

TEST(Sweep, EveryCellIsTheEvaluationOfItsState) {
  const Model& model = test_support::paperRobot();
  SweepSpec spec;
  spec.base = q0State(model);
  spec.axes = {axis(SweepParameter::PayloadMass, {0.0, 5.0, 12.5, 30.0}),
               axis(SweepParameter::Slope, {0.0, 10 * kDegree, 25 * kDegree})};
  SweepResult result = makeSweepResult(model.jointCount(), false, 0, cellCount(spec));
  ASSERT_EQ(result.count, 12);
  ASSERT_TRUE(runSweep(model, test_support::paperParameters(), spec, 2, result));
  for (long j = 0; j < 3; ++j) {
    for (long i = 0; i < 4; ++i) {
      State state = q0State(model);
      state.payload.mass = spec.axes[0].values[static_cast<std::size_t>(i)];
      state.slope = spec.axes[1].values[static_cast<std::size_t>(j)];
      expectCellIsEvaluation(model, result, i + 4 * j, state);
    }
  }
}

TEST(Sweep, EveryParameterSetsWhatItNames) {
  const Model& model = test_support::paperRobot();
  const std::vector<std::pair<SweepParameter, std::function<void(State&, double)>>> cases = {
      {SweepParameter::Heading, [](State& s, double v) { s.heading = v; }},
      {SweepParameter::Speed, [](State& s, double v) { s.platform.velocity.x() = v; }},
      {SweepParameter::Acceleration, [](State& s, double v) { s.platform.acceleration.x() = v; }},
      {SweepParameter::LateralAcceleration,
       [](State& s, double v) { s.platform.acceleration.y() = v; }},
      {SweepParameter::YawRate, [](State& s, double v) { s.platform.velocity.z() = v; }},
      {SweepParameter::JointPosition, [](State& s, double v) { s.q[1] = v; }},
  };
  for (const auto& [parameter, set] : cases) {
    SweepSpec spec;
    spec.base = q0State(model);
    spec.base.slope = 5 * kDegree;
    spec.axes = {axis(parameter, {-0.5, 0.1, 0.7}, 1)};
    SweepResult result = makeSweepResult(model.jointCount(), false, 0, 3);
    ASSERT_TRUE(runSweep(model, test_support::paperParameters(), spec, 1, result));
    for (long i = 0; i < 3; ++i) {
      State state = spec.base;
      set(state, spec.axes[0].values[static_cast<std::size_t>(i)]);
      expectCellIsEvaluation(model, result, i, state);
    }
  }
}

TEST(Sweep, ToolCellsPutTheToolOnTheTarget) {
  const Model& model = test_support::paperRobot();
  SweepSpec spec;
  spec.base = q0State(model);
  spec.axes = {axis(SweepParameter::ToolX, {-0.3, 0.0, 0.2, 0.45, 1.5}),
               axis(SweepParameter::ToolZ, {0.3, 0.6, 0.8})};
  SweepResult result = makeSweepResult(model.jointCount(), false, 0, cellCount(spec));
  ASSERT_TRUE(runSweep(model, test_support::paperParameters(), spec, 2, result));
  Workspace ws = makeWorkspace(model);
  computeBodyPoses(model, spec.base, ws);
  const Vec3 baseTool = ws.toolPose.translation - model.originR();
  long reached = 0;
  for (long c = 0; c < result.count; ++c) {
    const Vec3 target(spec.axes[0].values[static_cast<std::size_t>(c % 5)], baseTool.y(),
                      spec.axes[1].values[static_cast<std::size_t>(c / 5)]);
    if (result.reached[static_cast<std::size_t>(c)] == 0) {
      EXPECT_TRUE(std::isnan(result.tomMax[static_cast<std::size_t>(c)]));
      continue;
    }
    ++reached;
    State state = spec.base;
    state.q = result.q.col(c);
    for (int i = 0; i < model.jointCount(); ++i) {
      EXPECT_GE(state.q[i], model.joints()[static_cast<std::size_t>(i)].lowerLimit);
      EXPECT_LE(state.q[i], model.joints()[static_cast<std::size_t>(i)].upperLimit);
    }
    computeBodyPoses(model, state, ws);
    EXPECT_LT((ws.toolPose.translation - model.originR() - target).norm(), spec.ik.tolerance)
        << "cell " << c;
    expectCellIsEvaluation(model, result, c, state);
  }
  // 0.8 m above O_R every x within reach is reached from q0; near the base and low down the
  // elbow's ±120° keeps the tool out (the forearm cannot fold closer than 0.34 m).
  for (long i = 0; i < 4; ++i)
    EXPECT_EQ(result.reached[static_cast<std::size_t>(i + 10)], 1) << "x " << i;
  EXPECT_GE(reached, 5);
  // 1.5 m ahead is beyond the TX60's reach: marked, never a number.
  for (long j = 0; j < 3; ++j) EXPECT_EQ(result.reached[static_cast<std::size_t>(4 + 5 * j)], 0);
}

TEST(Sweep, ShardsAndThreadsChangeNoNumber) {
  const Model& model = test_support::paperRobot();
  SweepSpec spec;
  spec.base = q0State(model);
  spec.margins = true;
  spec.axes = {axis(SweepParameter::ToolY, {-0.4, -0.2, 0.0, 0.2, 0.4, 0.9}),
               axis(SweepParameter::PayloadMass, {0.0, 10.0, 20.0})};
  const long cells = cellCount(spec);
  SweepResult whole = makeSweepResult(model.jointCount(), true, 0, cells);
  ASSERT_TRUE(runSweep(model, test_support::paperParameters(), spec, 1, whole));
  for (const int shards : {1, 3, 4, 7}) {
    for (int s = 0; s < shards; ++s) {
      const CellRange range = shardRange(cells, s, shards);
      SweepResult part = makeSweepResult(model.jointCount(), true, range.first, range.count);
      ASSERT_TRUE(runSweep(model, test_support::paperParameters(), spec, 2, part));
      for (long k = 0; k < range.count; ++k) {
        const auto w = static_cast<std::size_t>(range.first + k), p = static_cast<std::size_t>(k);
        ASSERT_EQ(whole.reached[w], part.reached[p]);
        if (whole.reached[w] != 0) {
          EXPECT_EQ(whole.tomMax[w], part.tomMax[p]);
          EXPECT_EQ(whole.sigma[w], part.sigma[p]);
          EXPECT_TRUE(whole.torque.col(range.first + k) == part.torque.col(k));
          EXPECT_TRUE(whole.marginChange.col(range.first + k)
                          .cwiseEqual(part.marginChange.col(k))
                          .select(1, whole.marginChange.col(range.first + k)
                                         .array()
                                         .isNaN()
                                         .cast<double>()
                                         .matrix())
                          .isOnes());
        }
        EXPECT_TRUE(whole.q.col(range.first + k) == part.q.col(k));
        EXPECT_TRUE(whole.marginStatus.col(range.first + k) == part.marginStatus.col(k));
      }
    }
  }
}

std::vector<double> evenly(double from, double to, int count) {
  std::vector<double> values;
  for (int k = 0; k < count; ++k) values.push_back(from + (to - from) * k / (count - 1));
  return values;
}

// Seeding each cell's IK from its solved neighbour reaches every target the IK reaches from
// the base state (solved here, cell by cell, from the base state alone), and more: targets
// only the other branch of the elbow reaches, where the neighbours lead. Every reached cell
// puts the tool on its target, and cellState of any cell alone gives the map's joints.
TEST(Sweep, NeighbourSeedingReachesWhatTheBaseStateReachesAndMore) {
  const Model& model = test_support::paperRobot();
  for (const SweepParameter second : {SweepParameter::ToolY, SweepParameter::ToolZ}) {
    SweepSpec spec;
    spec.base = q0State(model);
    spec.base.q[2] = model.joints()[2].lowerLimit;
    spec.axes = {axis(SweepParameter::ToolX, evenly(-0.6, 0.9, 31)),
                 axis(second, evenly(second == SweepParameter::ToolY ? -0.75 : 0.0, 0.75, 31))};
    SweepResult result = makeSweepResult(model.jointCount(), false, 0, cellCount(spec));
    ASSERT_TRUE(runSweep(model, test_support::paperParameters(), spec, 2, result));
    PositionIkWorkspace ik(model);
    Eigen::VectorXd q(model.jointCount());
    long fromBase = 0, seeded = 0;
    for (long c = 0; c < result.count; ++c) {
      const auto s = static_cast<std::size_t>(c);
      Vec3 target = toolPositionInR(model, spec.base.q, ik);
      target.x() = spec.axes[0].values[static_cast<std::size_t>(c % 31)];
      target[second == SweepParameter::ToolY ? 1 : 2] =
          spec.axes[1].values[static_cast<std::size_t>(c / 31)];
      const bool base = solvePositionIk(model, spec.base.q, target, spec.ik, ik, q);
      fromBase += base ? 1 : 0;
      seeded += result.reached[s];
      if (base) {
        EXPECT_EQ(result.reached[s], 1) << "cell " << c;
      }
      if (result.reached[s] == 0) continue;
      EXPECT_LT((toolPositionInR(model, result.q.col(c), ik) - target).norm(), spec.ik.tolerance);
      if (c % 7 != 0) continue;
      SweepWorkspace alone(model, spec);
      State state = spec.base;
      ASSERT_TRUE(cellState(model, spec, c, alone, state));
      EXPECT_TRUE(state.q == result.q.col(c)) << "cell " << c;
    }
    // In the vertical plane the elbow must flip to reach low and near the base.
    if (second == SweepParameter::ToolZ) {
      EXPECT_GT(seeded, fromBase + 50);
    }
    std::printf("tool x × %s: %ld of %ld cells reached from the base state, %ld seeded\n",
                second == SweepParameter::ToolY ? "y" : "z", fromBase, result.count, seeded);
  }
}

TEST(Sweep, ShardRangesCoverTheCellsOnce) {
  for (const long cells : {1L, 7L, 100L, 10001L}) {
    for (const int shards : {1, 2, 3, 8}) {
      long next = 0;
      for (int s = 0; s < shards; ++s) {
        const CellRange range = shardRange(cells, s, shards);
        EXPECT_EQ(range.first, next);
        next += range.count;
      }
      EXPECT_EQ(next, cells);
    }
  }
  EXPECT_THROW((void)shardRange(10, 4, 4), std::invalid_argument);
  EXPECT_THROW((void)shardRange(10, -1, 4), std::invalid_argument);
}

TEST(Sweep, ACellAllocatesNothing) {
  if (!test_support::allocationCountingAvailable())
    GTEST_SKIP() << "allocation counting unavailable";
  const Model& model = test_support::paperRobot();
  SweepSpec spec;
  spec.base = q0State(model);
  spec.margins = true;
  spec.axes = {axis(SweepParameter::ToolX, {0.1, 0.3}), axis(SweepParameter::Slope, {0.0, 0.1})};
  SweepResult result = makeSweepResult(model.jointCount(), true, 0, cellCount(spec));
  SweepWorkspace ws(model, spec);
  computeCell(model, test_support::paperParameters(), spec, 0, ws, result);
  const test_support::AllocationCount count;
  for (long c = 0; c < result.count; ++c)
    computeCell(model, test_support::paperParameters(), spec, c, ws, result);
  EXPECT_EQ(count.count(), 0);
}

}  // namespace
}  // namespace tipover
