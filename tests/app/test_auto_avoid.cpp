// Auto-avoid as the simulator (issue 9, item 5) and the teaching preset (Done-when 4): the
// platform task clamps at standstill (against the closed form of constant acceleration), the
// run never turns the platform, stops at its first safe instant as the same run would
// (a prefix of the full run), and the shipped preset tips without avoidance and stays upright
// with scheme 3.
#include <gtest/gtest.h>

#include <cmath>

#include "support/paper_robot.hpp"
#include "tipover/app/auto_avoid.hpp"
#include "tipover/core/paper_cases.hpp"
#include "tipover/io/json_io.hpp"
#include "tipover/io/scenario_json.hpp"

using namespace tipover;
using test_support::paperParameters;
using test_support::paperRobot;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The largest change of any axis's TOM between two consecutive samples.
double largestTomChange(const SimulationHistory& history) {
  const Eigen::MatrixXd& tom = history.tom;
  return (tom.rightCols(tom.cols() - 1) - tom.leftCols(tom.cols() - 1)).cwiseAbs().maxCoeff();
}

// The near-tipping session's state: the arm stretched forward with 20 kg, braking at 3 m/s².
State nearTipping() {
  State s = makeState(paperRobot());
  s.q << 0.0, kPi / 2, -0.2, 0.0, 0.3, 0.0;
  s.platform.velocity = Vec3(0.3, 0.0, 0.0);
  s.platform.acceleration = Vec3(-3.0, 0.0, 0.0);
  s.payload.mass = 20.0;
  s.payload.com = Vec3(0.0, 0.0, 0.05);
  return s;
}

}  // namespace

TEST(AutoAvoid, BrakingClampsAtStandstillAndAccelerationIsHonoured) {
  PlatformMotion motion;
  motion.velocity = Vec3(0.3, 0.1, -0.2);
  motion.acceleration = Vec3(-3.0, 0.5, 1.0);  // v_x brakes, v_y speeds up, ω_z brakes
  const PlatformProfile profile = clampedAtStandstill(motion, 2.0);
  for (double t : {0.0, 0.05, 0.0999, 0.1, 0.15, 0.1999, 0.2, 0.5, 1.9}) {
    const Vec3 v = profile.velocity(t);
    // v + a t until each braking component reaches zero (−v/a: 0.1 s, 0.2 s), zero after.
    EXPECT_NEAR(v.x(), t < 0.1 ? 0.3 - 3.0 * t : 0.0, 1e-12) << t;
    EXPECT_NEAR(v.y(), 0.1 + 0.5 * t, 1e-12) << t;
    EXPECT_NEAR(v.z(), t < 0.2 ? -0.2 + 1.0 * t : 0.0, 1e-12) << t;
  }
  // Standstill past the run's end needs no piece.
  EXPECT_EQ(clampedAtStandstill(motion, 0.05).segments.size(), 1u);
}

TEST(AutoAvoid, TheRunNeverTurnsNorReversesThePlatform) {
  const State from = nearTipping();
  Parameters parameters = paperParameters();
  parameters.scheme = AvoidanceScheme::ArmAndPlatform;
  const Scenario scenario = avoidanceScenario(paperRobot(), parameters, from, 0.5);
  const Simulation run = simulate(paperRobot(), scenario);
  const SimulationHistory& h = run.history;
  for (int k = 0; k < h.samples(); ++k) {
    // The integration's rounding at standstill aside (1e-17 m/s).
    EXPECT_GE(h.platformVelocity(0, k), -1e-12) << h.time[static_cast<std::size_t>(k)];
    EXPECT_EQ(h.platformVelocity(1, k), 0.0);
    EXPECT_EQ(h.platformVelocity(2, k), 0.0);
    EXPECT_EQ(h.heading[static_cast<std::size_t>(k)], from.heading);
  }
  // The task itself is at standstill from 0.1 s on: what v_x has then is the avoidance's.
  EXPECT_EQ(scenario.platform.velocity(0.1).x(), 0.0);
}

TEST(AutoAvoid, StopsAtTheFirstSafeInstantAsTheSameRunWould) {
  // TOM_2 just below the state's static margin: the run becomes safe once the braking ends.
  const State from = nearTipping();
  Parameters parameters = paperParameters();
  parameters.scheme = AvoidanceScheme::ArmAndPlatform;
  Workspace ws = makeWorkspace(paperRobot());
  State still = from;
  still.platform = PlatformMotion{};
  const double staticTomMax = evaluate(paperRobot(), parameters, still, ws).tomMax;
  parameters.margins.tom2 = staticTomMax + 5.0;
  ASSERT_LT(parameters.margins.tom2, parameters.margins.tom1);
  const Scenario scenario = avoidanceScenario(paperRobot(), parameters, from, 1.0);
  const Simulation full = simulate(paperRobot(), scenario);
  const int safe = firstSafeSample(full.history);
  ASSERT_LT(safe, full.history.samples() - 1) << "the full run never becomes safe";
  EXPECT_NE(full.history.status[static_cast<std::size_t>(safe - 1)], TipOverStatus::Safe);
  SimulationControl control;
  const std::optional<Simulation> stopped = simulateUntilSafe(paperRobot(), scenario, control);
  ASSERT_TRUE(stopped.has_value());
  const SimulationHistory& h = stopped->history;
  ASSERT_EQ(h.samples(), safe + 1);
  EXPECT_EQ(h.status.back(), TipOverStatus::Safe);
  EXPECT_EQ(h.q, full.history.q.leftCols(safe + 1));
  EXPECT_EQ(h.tom, full.history.tom.leftCols(safe + 1));
}

TEST(AutoAvoid, ARunNeverSafeGoesOnForTheTimeSet) {
  Parameters parameters = paperParameters();
  const Scenario scenario = avoidanceScenario(paperRobot(), parameters, nearTipping(), 0.2);
  SimulationControl control;
  const std::optional<Simulation> run = simulateUntilSafe(paperRobot(), scenario, control);
  ASSERT_TRUE(run.has_value());
  EXPECT_NEAR(run->history.time.back(), 0.2, 1e-12);
}

TEST(TeachingPreset, TipsWithoutAvoidanceAndStaysUprightWithScheme3) {
  const std::string file = TIPOVER_SCENARIOS_DIR "/teaching-braking-downhill.json";
  const Scenario withAvoidance =
      parseScenarioJson(paperRobot(), paperParameters(), readInputFile(file), file);
  ASSERT_EQ(withAvoidance.parameters.scheme, AvoidanceScheme::ArmAndPlatform);
  Scenario without = withAvoidance;
  without.parameters.scheme = AvoidanceScheme::None;
  const Simulation tipping = simulate(paperRobot(), without);
  const Simulation upright = simulate(paperRobot(), withAvoidance);
  EXPECT_GT(tipping.summary.tomMax, 0.0);  // a wheel lifts: TOM_max crosses 0
  EXPECT_FALSE(tipping.summary.stable);
  EXPECT_LT(upright.summary.tomMax, 0.0);
  EXPECT_TRUE(upright.summary.stable);
  // Avoidance that keeps it upright adds no jolt of its own: no "stop" instant, and no
  // tip-over moment changes from one sample to the next by more than braking does without it.
  EXPECT_FALSE(upright.summary.stopRequested);
  EXPECT_LE(largestTomChange(upright.history), largestTomChange(tipping.history));
}
