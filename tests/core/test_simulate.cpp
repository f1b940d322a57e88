// The closed-loop simulator: its Jacobian against finite differences of the forward
// kinematics, the recorded rates and accelerations against finite differences of the
// recorded motion, trajectories and profiles against their closed forms, limits, and the
// scenario checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <new>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "support/allocation_counter.hpp"
#include "support/paper_robot.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/core/paper_cases.hpp"
#include "tipover/core/simulate.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover {
namespace {

constexpr double kPi = std::numbers::pi;

using test_support::paperRobot;

Eigen::VectorXd q0() {
  Eigen::VectorXd q(6);
  q << kPi / 12, kPi / 2, -2 * kPi / 3, 0.0, kPi / 6, 0.0;
  return q;
}

// At rest on flat ground at q0, arm held, v_x = 0.1 m/s, no avoidance, 0.2 s.
Scenario cruise() {
  Scenario scenario;
  scenario.initial = makeState(paperRobot());
  scenario.initial.q = q0();
  scenario.platform.segments = {{0.0, Vec3(0.1, 0.0, 0.0), Vec3::Zero()}};
  scenario.duration = 0.2;
  scenario.parameters = test_support::paperParameters();
  scenario.parameters.scheme = AvoidanceScheme::None;
  return scenario;
}

Vec3 toolPosition(const Model& model, const Eigen::VectorXd& q) {
  State state = makeState(model);
  state.q = q;
  Workspace ws = makeWorkspace(model);
  computeBodyPoses(model, state, ws);
  return ws.toolPose.translation;
}

std::string invalidMessage(const Scenario& scenario) {
  try {
    validateScenario(paperRobot(), scenario);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(ToolJacobian, MatchesCentralDifferencesOfTheForwardKinematics) {
  const Model& model = paperRobot();
  Eigen::VectorXd q = q0();
  for (const Eigen::VectorXd& offset :
       {Eigen::VectorXd::Zero(6).eval(),
        (Eigen::VectorXd(6) << 0.4, -0.7, 0.9, 1.1, -0.6, 0.3).finished()}) {
    q = q0() + offset;
    State state = makeState(model);
    state.q = q;
    Workspace ws = makeWorkspace(model);
    computeBodyPoses(model, state, ws);
    Eigen::Matrix<double, 3, Eigen::Dynamic> jacobian(3, 6);
    toolPositionJacobian(model, {}, ws, jacobian);  // every joint may move
    constexpr double h = 1e-6;
    for (int j = 0; j < 6; ++j) {
      Eigen::VectorXd plus = q, minus = q;
      plus[j] += h;
      minus[j] -= h;
      const Vec3 difference = (toolPosition(model, plus) - toolPosition(model, minus)) / (2 * h);
      EXPECT_LT((jacobian.col(j) - difference).norm(), 1e-8) << "joint " << j;
    }
  }
}

TEST(Simulate, ConstantVelocityWithTheArmHeldKeepsTomConstant) {
  const Simulation run = simulate(paperRobot(), cruise());
  const SimulationHistory& h = run.history;
  ASSERT_EQ(h.samples(), 201);
  for (int k = 0; k < h.samples(); ++k) {
    for (int i = 0; i < 4; ++i) EXPECT_EQ(h.tom(i, k), h.tom(i, 0)) << "sample " << k;
    EXPECT_EQ(h.qd.col(k).norm(), 0.0);
    EXPECT_EQ(h.platformAcceleration.col(k).norm(), 0.0);
  }
  // docs/theory.md, hand computation at q0 on flat ground: TOA12 −412.99, TOA24 −441.23,
  // TOA43 −616.35, TOA31 −517.47 N·m (a constant velocity adds no load).
  EXPECT_NEAR(h.tom(0, 0), -412.99, 0.01);
  EXPECT_NEAR(h.tom(1, 0), -441.23, 0.01);
  EXPECT_NEAR(h.tom(2, 0), -616.35, 0.01);
  EXPECT_NEAR(h.tom(3, 0), -517.47, 0.01);
  EXPECT_TRUE(run.summary.stable);
  EXPECT_EQ(run.summary.steps, 200);
}

// qd_k = (q_{k+1} − q_k)/Δt, qdd_k = (qd_k − qd_{k−1})/Δt, ξ̇_k = (ξ_{k+1} − ξ_k)/Δt, and the
// recorded loads are those of the recorded state.
void expectConsistentHistory(const Model& model, const Scenario& scenario, const Simulation& run) {
  const SimulationHistory& h = run.history;
  const double dt = scenario.parameters.period;
  for (int k = 0; k + 1 < h.samples(); ++k) {
    const Eigen::VectorXd rate = (h.q.col(k + 1) - h.q.col(k)) / dt;
    EXPECT_LT((rate - h.qd.col(k)).cwiseAbs().maxCoeff(), 1e-9) << "sample " << k;
    if (k > 0) {
      const Eigen::VectorXd acceleration = (h.qd.col(k) - h.qd.col(k - 1)) / dt;
      EXPECT_LT((acceleration - h.qdd.col(k)).cwiseAbs().maxCoeff(), 1e-6) << "sample " << k;
    }
    const Vec3 platformAcceleration =
        (h.platformVelocity.col(k + 1) - h.platformVelocity.col(k)) / dt;
    EXPECT_LT((platformAcceleration - h.platformAcceleration.col(k)).cwiseAbs().maxCoeff(), 1e-9);
  }
  Workspace ws = makeWorkspace(model);
  for (int k : {0, h.samples() / 3, h.samples() - 1}) {
    const State state = recordedState(scenario, h, k);
    const Report& report = evaluate(model, scenario.parameters, state, ws);
    for (int i = 0; i < model.axisCount(); ++i) EXPECT_NEAR(report.tom[i], h.tom(i, k), 1e-9);
    EXPECT_NEAR(report.sigma, h.sigma[static_cast<std::size_t>(k)], 1e-6);
  }
}

TEST(Simulate, RecordedRatesAndAccelerationsAreThoseOfTheIntegratedMotion) {
  const Model& model = paperRobot();
  for (const Scenario& scenario :
       {paperCase(model, test_support::paperParameters(), 3, AvoidanceScheme::ArmAdjustment),
        paperCase(model, test_support::paperParameters(), 2, AvoidanceScheme::ArmAdjustment)}) {
    Scenario shorter = scenario;
    shorter.duration = 0.3;
    SCOPED_TRACE(shorter.name);
    expectConsistentHistory(model, shorter, simulate(model, shorter));
  }
}

TEST(Simulate, TurningOnASlopeIntegratesTheHeading) {
  Scenario scenario = cruise();
  scenario.initial.slope = 5.0 * kPi / 180;
  scenario.platform.segments = {{0.0, Vec3(0.1, 0.0, 0.2), Vec3(0.0, 0.0, 0.5)}};
  const Simulation run = simulate(paperRobot(), scenario);
  const SimulationHistory& h = run.history;
  for (int k = 0; k < h.samples(); ++k) {
    const double t = h.time[static_cast<std::size_t>(k)];
    EXPECT_NEAR(h.platformVelocity(2, k), 0.2 + 0.5 * t, 1e-12);
    EXPECT_NEAR(h.heading[static_cast<std::size_t>(k)], 0.2 * t + 0.25 * t * t, 1e-12);  // ∫ω dt
  }
  expectConsistentHistory(paperRobot(), scenario, run);
}

TEST(Simulate, JointWaypointsArePassedOnTime) {
  Scenario scenario = cruise();
  scenario.duration = 1.0;
  scenario.arm.kind = ArmTaskKind::JointTrajectory;
  Eigen::VectorXd first = q0(), second = q0();
  first[0] += 0.2;
  first[4] -= 0.1;
  second[1] -= 0.3;
  scenario.arm.waypoints = {{0.4, first}, {0.8, second}};
  for (JointInterpolation interpolation :
       {JointInterpolation::Linear, JointInterpolation::Smooth}) {
    scenario.arm.interpolation = interpolation;
    const SimulationHistory h = simulate(paperRobot(), scenario).history;
    EXPECT_LT((h.q.col(400) - first).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((h.q.col(800) - second).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((h.q.col(1000) - second).cwiseAbs().maxCoeff(), 1e-12);
    // Halfway between the waypoints both interpolations are at the mean.
    EXPECT_LT((h.q.col(600) - 0.5 * (first + second)).cwiseAbs().maxCoeff(), 1e-12);
    if (interpolation == JointInterpolation::Linear) {
      EXPECT_NEAR(h.qd(0, 100), 0.2 / 0.4, 1e-9);
    } else {
      // 3s² − 2s³ has zero slope at the waypoints: over the first period after one the
      // largest joint change (0.3 rad) moves by 0.3 · 3s² with s = Δt / 0.4 s.
      const double s = 1e-3 / 0.4;
      EXPECT_NEAR(h.qd.col(400).cwiseAbs().maxCoeff(), 0.3 * (3 * s * s - 2 * s * s * s) / 1e-3,
                  1e-9);
    }
  }
}

// One second of cruise() with joint 2 asked to reach its upper limit at 0.1 s: 0.52 rad in
// 0.1 s, 5.2 rad/s asked, 2 allowed.
Scenario joint2ToItsUpperLimit() {
  Scenario scenario = cruise();
  scenario.duration = 1.0;
  scenario.arm.kind = ArmTaskKind::JointTrajectory;
  Eigen::VectorXd target = q0();
  target[1] = paperRobot().joints()[1].upperLimit;
  scenario.arm.waypoints = {{0.1, target}};
  return scenario;
}

TEST(Simulate, RatesAndPositionsStayWithinTheLimits) {
  const Model& model = paperRobot();
  const SimulationHistory h = simulate(model, joint2ToItsUpperLimit()).history;
  double fastest = 0.0;
  for (int k = 0; k < h.samples(); ++k) {
    for (int i = 0; i < 6; ++i) {
      EXPECT_LE(std::abs(h.qd(i, k)), model.joints()[i].velocityLimit);
      EXPECT_GE(h.q(i, k), model.joints()[i].lowerLimit);
      EXPECT_LE(h.q(i, k), model.joints()[i].upperLimit);
    }
    fastest = std::max(fastest, h.qd(1, k));
  }
  EXPECT_EQ(fastest, model.joints()[1].velocityLimit);
  EXPECT_EQ(h.q(1, h.samples() - 1), model.joints()[1].upperLimit);  // reached, not passed
}

TEST(Simulate, AJointBrakesAtTenRadPerSecondSquaredIntoItsLimit) {
  // Joint 2 runs at its 2 rad/s limit towards its upper limit. Braking at a = 10 rad/s²
  // (docs/theory.md, "Joint limits") takes v/a = 0.2 s and v²/2a = 0.2 rad: it must start
  // when the limit is that far away, never brake harder, and come to rest on the limit.
  const Model& model = paperRobot();
  const Scenario scenario = joint2ToItsUpperLimit();
  const SimulationHistory h = simulate(model, scenario).history;
  const double limit = model.joints()[1].upperLimit, speed = model.joints()[1].velocityLimit;
  const double a = 10.0, dt = scenario.parameters.period;
  int brakingStarts = -1, stopped = -1;
  for (int k = 1; k < h.samples(); ++k) {
    EXPECT_GE(h.qdd(1, k), -a * (1.0 + 1e-9)) << "t = " << h.time[static_cast<std::size_t>(k)];
    if (brakingStarts < 0 && h.qd(1, k) < speed) brakingStarts = k;
    if (stopped < 0 && h.qd(1, k) == 0.0) stopped = k;
  }
  ASSERT_GT(brakingStarts, 0);
  ASSERT_GT(stopped, brakingStarts);
  EXPECT_NEAR(limit - h.q(1, brakingStarts), speed * speed / (2.0 * a), speed * dt);
  EXPECT_NEAR((stopped - brakingStarts) * dt, speed / a, 2.0 * dt);
  EXPECT_EQ(h.q(1, stopped), limit);
}

TEST(Simulate, PlatformVelocityIsClampedToItsLimits) {
  Scenario scenario = cruise();
  scenario.duration = 1.0;
  scenario.platform.segments = {{0.0, Vec3(0.3, 0.0, 0.0), Vec3(0.5, 0.0, 0.0)}};
  const Model& model = paperRobot();
  const SimulationHistory h = simulate(model, scenario).history;
  EXPECT_NEAR(h.platformVelocity(0, 100), 0.35, 1e-12);
  EXPECT_EQ(h.platformVelocity(0, 1000), scenario.parameters.platformVelocityMax.x());
}

TEST(Simulate, AllocatesNothingPerStep) {
  if (!test_support::allocationCountingAvailable())
    GTEST_SKIP() << "allocation counting needs glibc and no AddressSanitizer";
  const Model& model = paperRobot();
  for (const Scenario& preset :
       {paperCase(model, test_support::paperParameters(), 2, AvoidanceScheme::ArmAdjustment),
        paperCase(model, test_support::paperParameters(), 4, AvoidanceScheme::ArmAndPlatform)}) {
    long counts[2] = {0, 0};
    const double durations[2] = {0.25, 1.0};
    for (int run = 0; run < 2; ++run) {
      Scenario scenario = preset;
      scenario.duration = durations[run];
      const test_support::AllocationCount allocations;
      const Simulation simulation = simulate(model, scenario);
      counts[run] = allocations.count();
      EXPECT_EQ(simulation.history.samples(), static_cast<int>(durations[run] * 1000) + 1);
    }
    EXPECT_EQ(counts[0], counts[1]) << preset.name;
  }
}

TEST(SimulationControl, ReportsProgressAndRecordsWhatThePlainRunRecords) {
  const Model& model = paperRobot();
  const Scenario scenario =
      paperCase(model, test_support::paperParameters(), 4, AvoidanceScheme::ArmAndPlatform);
  SimulationControl control;
  control.progressInterval = 250;
  std::vector<std::pair<long, long>> reports;
  control.progress = [&](long done, long total) { reports.emplace_back(done, total); };
  const std::optional<Simulation> controlled = simulate(model, scenario, control);
  ASSERT_TRUE(controlled.has_value());
  // 2 s at 1 ms: 2001 samples, a report after every 250 periods and one at the end.
  ASSERT_EQ(reports.size(), 9u);
  for (std::size_t i = 0; i + 1 < reports.size(); ++i) {
    EXPECT_EQ(reports[i].first, 250 * static_cast<long>(i + 1));
    EXPECT_EQ(reports[i].second, 2001);
  }
  EXPECT_EQ(reports.back(), std::make_pair(2001L, 2001L));
  const Simulation plain = simulate(model, scenario);
  EXPECT_EQ(controlled->history.tom, plain.history.tom);
  EXPECT_EQ(controlled->history.q, plain.history.q);
  EXPECT_EQ(controlled->summary.rmsSqrtSigma, plain.summary.rmsSqrtSigma);
}

TEST(SimulationControl, AStopPredicateEndsTheRunAsAShorterRunWould) {
  const Model& model = paperRobot();
  Scenario scenario =
      paperCase(model, test_support::paperParameters(), 4, AvoidanceScheme::ArmAndPlatform);
  constexpr long kStop = 700;
  SimulationControl control;
  long asked = 0;
  control.stopAt = [&asked](const SimulationHistory&, long sample) {
    ++asked;
    return sample == kStop;
  };
  const std::optional<Simulation> stopped = simulate(model, scenario, control);
  ASSERT_TRUE(stopped.has_value());
  EXPECT_EQ(asked, kStop + 1);  // once per sample up to the stop: one run
  scenario.duration = kStop * scenario.parameters.period;
  const Simulation shorter = simulate(model, scenario);
  ASSERT_EQ(stopped->history.samples(), kStop + 1);
  EXPECT_EQ(stopped->history.tom, shorter.history.tom);
  EXPECT_EQ(stopped->history.q, shorter.history.q);
  EXPECT_EQ(stopped->history.platformVelocity, shorter.history.platformVelocity);
  EXPECT_EQ(stopped->history.status, shorter.history.status);
  EXPECT_EQ(stopped->summary.steps, shorter.summary.steps);
  EXPECT_EQ(stopped->summary.rmsSqrtSigma, shorter.summary.rmsSqrtSigma);
  EXPECT_EQ(stopped->summary.maxAbsDeltaTom, shorter.summary.maxAbsDeltaTom);
}

TEST(SimulationControl, AllocatesNothingPerPoll) {
  if (!test_support::allocationCountingAvailable())
    GTEST_SKIP() << "allocation counting needs glibc and no AddressSanitizer";
  const Model& model = paperRobot();
  long counts[2] = {0, 0};
  const double durations[2] = {0.25, 1.0};
  for (int run = 0; run < 2; ++run) {
    Scenario scenario =
        paperCase(model, test_support::paperParameters(), 4, AvoidanceScheme::ArmAndPlatform);
    scenario.duration = durations[run];
    SimulationControl control;
    control.progressInterval = 10;
    long reports = 0;
    control.progress = [&reports](long, long) { ++reports; };
    const test_support::AllocationCount allocations;
    const std::optional<Simulation> simulation = simulate(model, scenario, control);
    counts[run] = allocations.count();
    EXPECT_EQ(reports, static_cast<long>(durations[run] * 100) + 1);
  }
  EXPECT_EQ(counts[0], counts[1]);
}

TEST(SimulationControl, CancellingStopsTheRunAtTheNextPoll) {
  const Model& model = paperRobot();
  Scenario scenario =
      paperCase(model, test_support::paperParameters(), 3, AvoidanceScheme::ArmAdjustment);
  scenario.duration = 100.0;  // 100 001 samples: cancelled long before the end
  SimulationControl control;
  control.progressInterval = 10;
  long lastDone = 0;
  control.progress = [&](long done, long) {
    lastDone = done;
    if (done == 30) control.cancelRequested = true;
  };
  EXPECT_FALSE(simulate(model, scenario, control).has_value());
  EXPECT_EQ(lastDone, 30);  // polled again after ten more periods, then stopped

  SimulationControl zero;
  zero.progressInterval = 0;
  EXPECT_THROW((void)simulate(model, cruise(), zero), std::invalid_argument);
}

TEST(AvoidanceScenario, HoldsTheArmAndBrakesToStandstill) {
  const Model& model = paperRobot();
  State from = makeState(model);
  from.q = q0();
  from.qd.setConstant(0.3);  // not part of the task
  from.platform.velocity = Vec3(0.1, 0.0, 0.05);
  from.platform.acceleration = Vec3(-2.0, 0.0, 0.0);  // braking: standstill at 0.05 s
  from.slope = 3.0 * kPi / 180.0;
  from.payload.mass = 4.0;
  Parameters options = test_support::paperParameters();
  options.scheme = AvoidanceScheme::None;
  options.period = 2e-3;
  const Simulation run = simulate(model, avoidanceScenario(model, options, from, 0.5));
  const SimulationHistory& h = run.history;
  ASSERT_EQ(h.samples(), 251);

  // Without avoidance the arm is held; v_x = 0.1 − 2t until 0.05 s, then 0 (never
  // reversing); ω_z stays, the heading turning at it. Every instant is the closed-form state
  // at rest relative to the platform.
  State still = from;
  still.qd.setZero();
  Workspace ws = makeWorkspace(model);
  for (int k : {0, 10, 125, 250}) {
    const double t = 2e-3 * k;
    const bool braking = t < 0.05;
    EXPECT_EQ(h.q.col(k), from.q);
    EXPECT_NEAR(h.platformVelocity(0, k), braking ? 0.1 - 2.0 * t : 0.0, 1e-12);
    EXPECT_EQ(h.platformVelocity(2, k), 0.05);
    EXPECT_NEAR(h.heading[static_cast<std::size_t>(k)], 0.05 * t, 1e-12);
    still.heading = h.heading[static_cast<std::size_t>(k)];
    still.platform.velocity = Vec3(braking ? 0.1 - 2.0 * t : 0.0, 0.0, 0.05);
    still.platform.acceleration = Vec3(braking ? -2.0 : 0.0, 0.0, 0.0);
    const Report& report = evaluate(model, options, still, ws);
    for (int i = 0; i < model.axisCount(); ++i)
      EXPECT_NEAR(h.tom(i, k), report.tom[static_cast<std::size_t>(i)], 1e-9);
  }
  for (int k = 0; k < h.samples(); ++k) EXPECT_GE(h.platformVelocity(0, k), -1e-12);

  // With Algorithm 1 the arm moves and the TOM transfer falls.
  options.scheme = AvoidanceScheme::ArmAndPlatform;
  const SimulationHistory avoided =
      simulate(model, avoidanceScenario(model, options, from, 0.5)).history;
  EXPECT_GT((avoided.q.col(250) - from.q).norm(), 1e-3);
  EXPECT_LT(avoided.sigma.back(), 0.9 * avoided.sigma.front());
}

TEST(ValidateScenario, NamesTheOffendingValue) {
  Scenario scenario = cruise();
  scenario.parameters.period = 0.0;
  EXPECT_NE(invalidMessage(scenario).find("time_step"), std::string::npos);

  scenario = cruise();
  scenario.initial.q[2] = -2.5;
  EXPECT_NE(invalidMessage(scenario).find("joint_3"), std::string::npos)
      << invalidMessage(scenario);

  scenario = cruise();
  scenario.arm.kind = ArmTaskKind::JointTrajectory;
  scenario.arm.waypoints = {{0.5, q0()}, {0.4, q0()}};
  EXPECT_NE(invalidMessage(scenario).find("arm.waypoints[1].time"), std::string::npos);

  scenario = cruise();
  scenario.platform.segments = {{0.0, Vec3(0.5, 0.0, 0.0), Vec3::Zero()}};
  EXPECT_NE(invalidMessage(scenario).find("platform[0].velocity[0]"), std::string::npos);

  scenario = cruise();
  scenario.parameters.jointGains = std::vector<double>(5, 1e-4);
  EXPECT_NE(invalidMessage(scenario).find("gains.joints: has 5 values, the arm has 6 joints"),
            std::string::npos)
      << invalidMessage(scenario);
}

}  // namespace
}  // namespace tipover
