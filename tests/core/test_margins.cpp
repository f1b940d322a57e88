// Margins in the user's units against the evaluation itself: the state moved by each margin
// has TOM_max at the threshold (to 1e-6 N·m) on the axis named, the state moved by 99 % of it
// is below; an unbounded margin stays below over its whole search range; a passed threshold
// is passed before any change. On random states of the paper robot, the small test robot with
// its profiles, random models and the shared third-party models.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "support/allocation_counter.hpp"
#include "support/paper_robot.hpp"
#include "support/random_model.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/core/margins.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover {
namespace {

namespace fs = std::filesystem;
using test::Rng;
constexpr double kPi = std::numbers::pi;
constexpr double kTomTolerance = 1e-6;  // N·m

// The state with one quantity moved by x >= 0.
using Move = std::function<State(double)>;

class MarginCheck {
 public:
  MarginCheck(const Model& model, const Parameters& parameters, const State& state,
              const Margins& margins)
      : model_(model),
        parameters_(parameters),
        state_(state),
        margins_(margins),
        ws_(makeWorkspace(model)) {}

  // Every threshold of `set` along `move`, searched up to `range`.
  void check(const MarginSet& set, const Move& move, double range, const std::string& what) {
    for (int k = 0; k < kMarginThresholdCount; ++k) {
      const Margin& margin = set[k];
      const double t = margins_.thresholds[k];
      SCOPED_TRACE(what + ", " + toString(static_cast<MarginThreshold>(k)) + " (" +
                   std::to_string(t) + " N·m): " + toString(margin.status));
      switch (margin.status) {
        case MarginStatus::Bounded:
          checkBounded(margin, t, move, range);
          break;
        case MarginStatus::AlreadyPassed:
          EXPECT_GE(tomMax(move(0.0)), t);
          break;
        case MarginStatus::Unbounded:
          checkUnbounded(t, move, range);
          break;
        case MarginStatus::Undefined:
          ADD_FAILURE() << "undefined";
          break;
      }
      ++counts_[static_cast<int>(margin.status)];
    }
  }

  const std::array<int, 4>& counts() const { return counts_; }

 private:
  double tomMax(const State& state) { return evaluate(model_, parameters_, state, ws_).tomMax; }

  void checkBounded(const Margin& margin, double t, const Move& move, double range) {
    EXPECT_GT(margin.change, 0.0);
    EXPECT_LE(margin.change, range);
    const Report& at = evaluate(model_, parameters_, move(margin.change), ws_);
    EXPECT_NEAR(at.tomMax, t, kTomTolerance);
    ASSERT_GE(margin.axis, 0);
    EXPECT_NEAR(at.tom[margin.axis], t, kTomTolerance) << "axis " << margin.axis;
    EXPECT_LT(tomMax(move(0.99 * margin.change)), t);
  }

  void checkUnbounded(double t, const Move& move, double range) {
    for (int j = 1; j <= 200; ++j) {
      const double x = range * j / 200.0;
      ASSERT_LT(tomMax(move(x)), t) << "at " << x;
    }
    for (double x = 1e-6 * range; x < range / 200.0; x *= 2.0) ASSERT_LT(tomMax(move(x)), t);
  }

  const Model& model_;
  const Parameters& parameters_;
  const State& state_;
  const Margins& margins_;
  Workspace ws_;
  std::array<int, 4> counts_{};
};

// The margins that are the state moved along one quantity, checked one by one.
std::array<int, 4> checkAllMargins(const Model& model, const Parameters& parameters,
                                   const State& state, const MarginOptions& options) {
  MarginWorkspace ws = makeMarginWorkspace(model, options);
  const Margins& m = computeMargins(model, parameters, state, options, ws);
  MarginCheck check(model, parameters, state, m);
  const auto moved = [&state](auto edit) {
    return [&state, edit](double x) {
      State s = state;
      edit(s, x);
      return s;
    };
  };
  check.check(m.payloadMass, moved([](State& s, double x) { s.payload.mass += x; }),
              options.payloadRange, "payload mass");
  Workspace poses = makeWorkspace(model);
  computeBodyPoses(model, state, poses);
  const Vec3 forceInTool =
      poses.toolPose.rotation.transpose() * options.toolForceDirection.normalized();
  check.check(m.toolForce,
              moved([&](State& s, double x) { s.toolWrench.head<3>() += x * forceInTool; }),
              options.toolForceRange, "tool force");
  const double aRange = options.accelerationRange;
  for (const int c : {0, 1}) {
    for (const double sign : {1.0, -1.0}) {
      const MarginSet& set = c == 0 ? (sign > 0 ? m.accelerationForward : m.accelerationBackward)
                                    : (sign > 0 ? m.accelerationLeft : m.accelerationRight);
      check.check(set, moved([=](State& s, double x) { s.platform.acceleration[c] += sign * x; }),
                  aRange, "acceleration " + std::to_string(c) + " " + std::to_string(sign));
    }
  }
  const double speed = state.platform.velocity.head<2>().norm();
  for (const double sign : {1.0, -1.0}) {
    check.check(sign > 0 ? m.yawRateLeft : m.yawRateRight,
                moved([=](State& s, double x) { s.platform.velocity.z() += sign * x; }),
                options.yawRateRange, "yaw rate " + std::to_string(sign));
    // The radius as the yaw rate it allows, from straight driving.
    MarginSet radius = sign > 0 ? m.turningRadiusLeft : m.turningRadiusRight;
    for (Margin& margin : radius) {
      EXPECT_EQ(margin.status == MarginStatus::Undefined, speed == 0.0);
      if (margin.status == MarginStatus::Bounded) margin.change = speed / margin.value;
    }
    if (speed > 0.0) {
      check.check(radius, moved([=](State& s, double x) { s.platform.velocity.z() = sign * x; }),
                  options.yawRateRange, "turning radius " + std::to_string(sign));
    }
  }
  check.check(m.slopeAtHeading, moved([](State& s, double x) { s.slope += x; }),
              kPi / 2 - state.slope, "slope at the heading");
  for (std::size_t k = 0; k < m.slopeHeadings.size(); ++k) {
    const double heading = m.slopeHeadings[k];
    check.check(m.slopeByHeading[k], moved([=](State& s, double x) {
                  s.slope = x;
                  s.heading = heading;
                }),
                kPi / 2, "slope at heading " + std::to_string(heading));
  }
  return check.counts();
}

// The worst heading is no better than any sampled one, and is reached where it says.
void checkWorstSlope(const Model& model, const Parameters& parameters, const State& state,
                     const MarginOptions& options) {
  MarginWorkspace ws = makeMarginWorkspace(model, options);
  const Margins& m = computeMargins(model, parameters, state, options, ws);
  Workspace eval = makeWorkspace(model);
  for (int k = 0; k < kMarginThresholdCount; ++k) {
    const Margin& worst = m.worstSlope[k];
    for (const MarginSet& set : m.slopeByHeading) {
      const Margin& sampled = set[k];
      if (worst.status == MarginStatus::AlreadyPassed) {
        EXPECT_EQ(sampled.status, MarginStatus::AlreadyPassed);
      } else if (worst.status == MarginStatus::Unbounded) {
        EXPECT_EQ(sampled.status, MarginStatus::Unbounded);
      } else if (sampled.status == MarginStatus::Bounded) {
        EXPECT_LE(worst.value, sampled.value + 1e-12);
      }
    }
    if (worst.status != MarginStatus::Bounded) continue;
    State s = state;
    s.slope = worst.value;
    s.heading = m.worstHeading[k];
    EXPECT_NEAR(evaluate(model, parameters, s, eval).tomMax, m.thresholds[k], kTomTolerance);
    EXPECT_GE(m.worstHeading[k], 0.0);
    EXPECT_LT(m.worstHeading[k], 2.0 * kPi);
  }
}

// The robot's own margins, and margins placed just above this state's TOM_max so that most
// margins are bounded.
std::vector<Parameters> withThresholds(const Model& model, const Parameters& parameters,
                                       const State& state) {
  Workspace ws = makeWorkspace(model);
  const double tomMax = evaluate(model, parameters, state, ws).tomMax;
  std::vector<Parameters> sets{parameters};
  if (tomMax < 0.0) {
    sets.push_back(parameters);
    sets.back().margins = {0.3 * tomMax, 0.7 * tomMax};
  }
  return sets;
}

std::array<int, 4> checkRandomStates(const Model& model, const Parameters& parameters,
                                     std::uint64_t seed, int states) {
  Rng rng(seed);
  std::array<int, 4> total{};
  const MarginOptions options;
  for (int j = 0; j < states; ++j) {
    const State state =
        j % 3 == 0 ? test::randomStateAtRest(model, rng) : test::randomMovingState(model, rng);
    for (const Parameters& thresholds : withThresholds(model, parameters, state)) {
      SCOPED_TRACE("state " + std::to_string(j) + ", TOM_2 " +
                   std::to_string(thresholds.margins.tom2));
      const std::array<int, 4> counts = checkAllMargins(model, thresholds, state, options);
      checkWorstSlope(model, thresholds, state, options);
      for (int k = 0; k < 4; ++k) total[k] += counts[k];
    }
  }
  return total;
}

TEST(Margins, PaperRobotRandomStates) {
  const std::array<int, 4> counts =
      checkRandomStates(test_support::paperRobot(), test_support::paperParameters(), 11, 24);
  // Something was measured, not only passed or out of range.
  EXPECT_GT(counts[static_cast<int>(MarginStatus::Bounded)], 0);
  EXPECT_GT(counts[static_cast<int>(MarginStatus::AlreadyPassed)], 0);
}

TEST(Margins, RandomModelsRandomStates) {
  Rng rng(7);
  int bounded = 0;
  for (int j = 0; j < 6; ++j) {
    SCOPED_TRACE("model " + std::to_string(j));
    const Model model = test::randomModel(rng);
    bounded += checkRandomStates(model, defaultParameters(model), 100 + j, 6)[0];
  }
  EXPECT_GT(bounded, 0);
}

LoadedRobot loadTestModel(const std::string& urdf, const std::string& profile) {
  LoadOptions options;
  options.urdfPath = urdf;
  options.profilePath = profile;
  return loadRobot(options);
}

TEST(Margins, SmallTestRobotWithEachProfile) {
  const std::string dir = std::string(TIPOVER_TEST_MODELS_DIR) + "/small_wmm/";
  for (const char* profile :
       {"", "two_joint_arm.profile.json", "triangle.profile.json", "pentagon.profile.json"}) {
    SCOPED_TRACE(profile);
    const std::string path = *profile ? dir + profile : "";
    const LoadedRobot robot = loadTestModel(dir + "small_wmm.urdf", path);
    EXPECT_GT(checkRandomStates(robot.model, robot.parameters, 3, 9)[0], 0);
  }
}

TEST(Margins, SharedModelsWithASupportPolygon) {
  const fs::path shared = TIPOVER_SHARED_MODELS_DIR;
  if (!fs::is_directory(shared))
    GTEST_SKIP() << "no shared models folder at " << shared
                 << " (../shared/models beside the checkout)";
  const std::string profiles = std::string(TIPOVER_TEST_MODELS_DIR) + "/shared/";
  const std::vector<std::pair<std::string, std::string>> models = {
      {"husky_ur5/husky_description/urdf/husky_ur5.urdf", ""},
      {"staubli_tx60/staubli_tx60_support/urdf/tx60.urdf", "tx60.profile.json"},
      {"ur5_ur10/ur_description/urdf/ur5.urdf", "ur5.profile.json"},
      {"ur5_ur10/ur_description/urdf/ur10.urdf", "ur10.profile.json"},
      {"panda/example-robot-data/robots/panda_description/urdf/panda.urdf", "panda.profile.json"}};
  for (const auto& [urdf, profile] : models) {
    SCOPED_TRACE(urdf);
    ASSERT_TRUE(fs::exists(shared / urdf)) << shared / urdf << " is missing";
    const LoadedRobot robot =
        loadTestModel((shared / urdf).string(), profile.empty() ? "" : profiles + profile);
    EXPECT_GT(checkRandomStates(robot.model, robot.parameters, 5, 6)[0], 0);
  }
}

TEST(Margins, ValuesAreTheQuantityAtTheThreshold) {
  const Model& model = test_support::paperRobot();
  State state = makeState(model);
  state.q << 0.0, kPi / 2, 0.0, 0.0, 0.0, 0.0;  // the arm stretched forward
  state.platform.velocity << 0.3, 0.0, 0.2;
  state.platform.acceleration << 0.4, -0.2, 0.0;
  state.slope = 0.05;
  state.heading = 0.3;
  const MarginOptions options;
  MarginWorkspace ws = makeMarginWorkspace(model, options);
  const Margins& m = computeMargins(model, test_support::paperParameters(), state, options, ws);
  const int tipping = static_cast<int>(MarginThreshold::Tipping);
  const auto expectValue = [&](const MarginSet& set, double x0, double sign) {
    ASSERT_EQ(set[tipping].status, MarginStatus::Bounded);
    EXPECT_DOUBLE_EQ(set[tipping].value, x0 + sign * set[tipping].change);
  };
  expectValue(m.payloadMass, 1.0, 1.0);
  expectValue(m.accelerationForward, 0.4, 1.0);
  expectValue(m.accelerationBackward, 0.4, -1.0);
  expectValue(m.accelerationLeft, -0.2, 1.0);
  expectValue(m.accelerationRight, -0.2, -1.0);
  expectValue(m.yawRateLeft, 0.2, 1.0);
  expectValue(m.yawRateRight, 0.2, -1.0);
  expectValue(m.slopeAtHeading, 0.05, 1.0);
  EXPECT_EQ(m.thresholds, (std::array<double, 3>{-600.0, -10.0, 0.0}));
  EXPECT_EQ(m.slopeHeadings.size(), 72u);
  EXPECT_DOUBLE_EQ(m.slopeHeadings[18], kPi / 2);
  // Braking (−x) loads the front axis, TOA12 (axis 0); accelerating the rear, TOA43 (axis 2).
  EXPECT_EQ(m.accelerationBackward[tipping].axis, 0);
  EXPECT_EQ(m.accelerationForward[tipping].axis, 2);
}

// docs/theory.md's hand computation: at q0 at rest on flat ground the system COM is at
// c = (0.05038, 0.01889, 0.35534) m; a platform acceleration a loads an axis at distance d
// from c's ground point by m a c_z against the weight's m g d, so it tips at a = g d / c_z, and
// a slope tips it at tan θ = d / c_z. The COM is given to 5e-6 m, hence the tolerances
// (3e-4 m/s², 1.5e-5 rad).
TEST(Margins, PaperRobotAtRestMatchesTheHandComputedStatics) {
  const Model& model = test_support::paperRobot();
  State state = makeState(model);
  state.q << kPi / 12, kPi / 2, model.joints()[2].lowerLimit, 0.0, kPi / 6, 0.0;
  const MarginOptions options;
  MarginWorkspace ws = makeMarginWorkspace(model, options);
  const Margins& m = computeMargins(model, test_support::paperParameters(), state, options, ws);
  const int tip = static_cast<int>(MarginThreshold::Tipping);
  const double g = 9.81, cx = 0.05038, cy = 0.01889, cz = 0.35534;
  const double front = 0.255 - cx, rear = 0.255 + cx, left = 0.2375 - cy, right = 0.2375 + cy;
  EXPECT_NEAR(m.accelerationForward[tip].value, g * rear / cz, 1e-3);  // tips back, TOA43
  EXPECT_EQ(m.accelerationForward[tip].axis, 2);
  EXPECT_NEAR(m.accelerationBackward[tip].value, -g * front / cz, 1e-3);  // forward, TOA12
  EXPECT_EQ(m.accelerationBackward[tip].axis, 0);
  EXPECT_NEAR(m.accelerationLeft[tip].value, g * right / cz, 1e-3);  // to the right, TOA31
  EXPECT_EQ(m.accelerationLeft[tip].axis, 3);
  EXPECT_NEAR(m.accelerationRight[tip].value, -g * left / cz, 1e-3);  // to the left, TOA24
  EXPECT_EQ(m.accelerationRight[tip].axis, 1);
  EXPECT_NEAR(m.slopeByHeading[0][tip].value, std::atan(rear / cz), 2e-5);    // facing uphill
  EXPECT_NEAR(m.slopeByHeading[36][tip].value, std::atan(front / cz), 2e-5);  // downhill
  EXPECT_NEAR(m.worstSlope[tip].value, std::atan(front / cz), 2e-5);
  EXPECT_NEAR(m.worstHeading[tip], kPi, 1e-9);
  // The payload is held 15 mm inside the front axle: no mass tips the robot.
  EXPECT_EQ(m.payloadMass[tip].status, MarginStatus::Unbounded);
  // At rest every turn is on the spot.
  EXPECT_EQ(m.turningRadiusLeft[tip].status, MarginStatus::Undefined);
}

TEST(Margins, RefusesAWorkspaceOrDirectionItCannotUse) {
  const Model& model = test_support::paperRobot();
  const State state = makeState(model);
  MarginOptions options;
  MarginWorkspace ws = makeMarginWorkspace(model, options);
  options.toolForceDirection = Vec3::Zero();
  EXPECT_THROW(computeMargins(model, test_support::paperParameters(), state, options, ws),
               std::invalid_argument);
  options = MarginOptions{};
  options.headingCount = 36;
  EXPECT_THROW(computeMargins(model, test_support::paperParameters(), state, options, ws),
               std::invalid_argument);
  Rng rng(1);
  const Model other = test::randomModel(rng);
  EXPECT_THROW(
      computeMargins(other, defaultParameters(other), makeState(other), MarginOptions{}, ws),
      std::invalid_argument);
  State shortQ = makeState(model);
  shortQ.q.resize(3);
  EXPECT_THROW(computeMargins(model, test_support::paperParameters(), shortQ, MarginOptions{}, ws),
               std::invalid_argument);
}

TEST(Margins, AllocateNothingAfterSetUp) {
  if (!test_support::allocationCountingAvailable())
    GTEST_SKIP() << "allocation counting needs glibc and no AddressSanitizer";
  const Model& model = test_support::paperRobot();
  Rng rng(5);
  const State state = test::randomMovingState(model, rng);
  const MarginOptions options;
  MarginWorkspace ws = makeMarginWorkspace(model, options);
  const test_support::AllocationCount allocations;
  for (int k = 0; k < 20; ++k)
    computeMargins(model, test_support::paperParameters(), state, options, ws);
  EXPECT_EQ(allocations.count(), 0);
  const MarginWorkspace another = makeMarginWorkspace(model, options);
  EXPECT_GT(allocations.count(), 0);  // the counter is live
}

}  // namespace
}  // namespace tipover
