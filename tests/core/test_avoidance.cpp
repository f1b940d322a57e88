// Online tip-over avoidance (Algorithm 1, Eq. 36): σ's gradients against independent
// estimates (Richardson-extrapolated differences of σ itself, a closed form for the
// platform's translation), the first-order decrease of σ along the arm step, Algorithm 1's
// branches and schemes, the limits, and the hot path's allocations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "support/allocation_counter.hpp"
#include "support/checks.hpp"
#include "support/paper_robot.hpp"
#include "support/random_model.hpp"
#include "support/reference.hpp"
#include "tipover/core/avoidance.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover::test {
namespace {

constexpr double kPi = std::numbers::pi;

// Case 3 of Section V.A: the arm at q0 with the 1 kg payload, driving straight at 0.1 m/s on
// flat ground. q0's q3 = −2π/3 is exactly joint 3's lower limit.
State paperCase3(const Model& model) {
  State state = makeState(model);
  state.q << kPi / 12, kPi / 2, model.joints()[2].lowerLimit, 0.0, kPi / 6, 0.0;
  state.platform.velocity.x() = 0.1;
  return state;
}

double sigmaOf(const Model& model, const State& state) {
  Workspace ws = makeWorkspace(model);
  return evaluate(model, defaultParameters(model), state, ws).sigma;
}

// f'(0) by Richardson extrapolation of two central differences, (4 D(h/2) − D(h)) / 3:
// error O(h⁴), independent of the step the code under test uses.
double richardsonDerivative(const std::function<double(double)>& f, double h) {
  const auto central = [&f](double step) { return (f(step) - f(-step)) / (2.0 * step); };
  return (4.0 * central(0.5 * h) - central(h)) / 3.0;
}

// ∂σ/∂q_j with everything else held, from σ alone.
double sigmaDerivativeQ(const Model& model, const State& state, int joint) {
  return richardsonDerivative(
      [&](double dq) {
        State probe = state;
        probe.q[joint] += dq;
        return sigmaOf(model, probe);
      },
      1e-3);
}

// ∂σ/∂ξ_next = ∂σ/∂ξ + (1/Δt) ∂σ/∂ξ̇: velocity and acceleration differentiated separately.
double sigmaDerivativeXi(const Model& model, const State& state, int component, double period) {
  const double byVelocity = richardsonDerivative(
      [&](double dv) {
        State probe = state;
        probe.platform.velocity[component] += dv;
        return sigmaOf(model, probe);
      },
      1e-3);
  const double byAcceleration = richardsonDerivative(
      [&](double da) {
        State probe = state;
        probe.platform.acceleration[component] += da;
        return sigmaOf(model, probe);
      },
      1e-2);
  return byVelocity + byAcceleration / period;
}

// Tolerance of a gradient comparison. Our central difference of ΔTOM (step 1e-5) errs by
// ~1e-10 of the gradient; the Richardson estimate of σ (steps 1e-3 and 5e-4) by about
// rounding/h ≈ 1e-16·σ/5e-4 plus h⁴-truncation, both below 1e-8 of the largest component
// for these models. 1e-7 of the largest component separates that from any real error.
double gradientTolerance(const Eigen::VectorXd& expected) {
  return 1e-7 * std::max(1.0, expected.cwiseAbs().maxCoeff());
}

void expectGradientsMatch(const Model& model, const State& state, double period) {
  Parameters options = defaultParameters(model);
  options.period = period;
  AvoidanceWorkspace ws = makeAvoidanceWorkspace(model);
  computeSigmaGradients(model, options, state, ws);
  const Suggestion& s = ws.suggestion;

  Eigen::VectorXd expectedQ(model.jointCount());
  for (int j = 0; j < model.jointCount(); ++j) expectedQ[j] = sigmaDerivativeQ(model, state, j);
  EXPECT_TRUE(allNear(expectedQ, s.sigmaGradientQ, gradientTolerance(expectedQ))) << "∂σ/∂q";

  Eigen::VectorXd expectedXi(3);
  for (int k = 0; k < 3; ++k) expectedXi[k] = sigmaDerivativeXi(model, state, k, period);
  const Eigen::VectorXd actualXi = s.sigmaGradientXi;
  EXPECT_TRUE(allNear(expectedXi, actualXi, gradientTolerance(expectedXi))) << "∂σ/∂ξ_next";
}

TEST(AvoidanceGradients, PaperRobotMatchesRichardsonEstimates) {
  const Model& model = test_support::paperRobot();
  const State straight = paperCase3(model);
  {
    SCOPED_TRACE("case 3, driving straight");
    expectGradientsMatch(model, straight, 1e-3);
  }
  State turning = straight;
  turning.qd << 0.3, -0.2, 0.4, 0.1, -0.5, 0.2;
  turning.qdd << 1.0, 0.5, -0.8, 0.2, 0.3, -0.1;
  turning.platform.velocity << 0.2, -0.05, 0.4;
  turning.platform.acceleration << 0.3, 0.1, -0.2;
  turning.slope = 0.08;
  turning.heading = 0.6;
  {
    SCOPED_TRACE("turning on a slope, arm moving, 10 ms period");
    expectGradientsMatch(model, turning, 1e-2);
  }
}

TEST(AvoidanceGradients, RandomModelsMatchRichardsonEstimates) {
  Rng rng(4101);
  for (int c = 0; c < 40; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const Model model = randomModel(rng);
    expectGradientsMatch(model, randomMovingState(model, rng), uniform(rng, 1e-3, 2e-2));
  }
}

// Driving straight on flat ground, σ depends on v_x only through the acceleration it implies:
// a translation a adds the d'Alembert force −m a at the system COM c, i.e. the moment
// −m c × a about O_M and no normal load, so ∂ΔTOM_i/∂a_x = o_i · (−m c × e_x) = −m c_z o_iy
// and ∂σ/∂ξ_next,x = (1/Δt) Σ ΔTOM_i (−m c_z o_iy). m and c come from the reference.
TEST(AvoidanceGradients, PlatformTranslationMatchesTheClosedForm) {
  const Model& model = test_support::paperRobot();
  const State state = paperCase3(model);
  Parameters options = test_support::paperParameters();
  AvoidanceWorkspace ws = makeAvoidanceWorkspace(model);
  computeSigmaGradients(model, options, state, ws);

  const std::vector<BodyInM> bodies = bodiesInM(model, state.q, state.payload);
  const double mass = totalMass(bodies);
  const Vec3 com = centerOfMass(bodies);
  Workspace evaluation = makeWorkspace(model);
  const Report& report = evaluate(model, options, state, evaluation);
  double expectedX = 0.0, expectedY = 0.0;
  for (int i = 0; i < model.axisCount(); ++i) {
    const Vec3 o = axisDirection(model.polygon(), i);
    expectedX += report.deltaTom[i] * (-mass * com.z() * o.y()) / options.period;
    expectedY += report.deltaTom[i] * (mass * com.z() * o.x()) / options.period;
  }
  const double scale = std::abs(expectedX) + std::abs(expectedY);
  EXPECT_NEAR(ws.suggestion.sigmaGradientXi.x(), expectedX, 1e-9 * scale);
  EXPECT_NEAR(ws.suggestion.sigmaGradientXi.y(), expectedY, 1e-9 * scale);
}

// Along the arm's step σ falls at −∇σ · Δq̇ to first order: the change over a period Δt
// matches that rate to O(Δt) and the relative mismatch shrinks in proportion to Δt.
TEST(AvoidanceArm, StepLowersSigmaToFirstOrder) {
  const Model& model = test_support::paperRobot();
  const State state = paperCase3(model);
  const double sigma = sigmaOf(model, state);

  double previousMismatch = 0.0;
  for (const double period : {1e-3, 1e-4}) {
    SCOPED_TRACE("period " + std::to_string(period));
    Parameters options = test_support::paperParameters();
    options.sequential = true;  // Algorithm 1 read strictly sequentially
    options.period = period;
    AvoidanceWorkspace ws = makeAvoidanceWorkspace(model);
    const Suggestion& s = suggestAvoidance(model, options, state, ws);
    ASSERT_EQ(s.action, AvoidanceAction::AdjustArm);

    // Eq. 36 with joint 3 pinned at its lower limit: the rate k‖∇σ‖² over the free joints.
    double freeRate = 0.0;
    for (int j = 0; j < model.jointCount(); ++j) {
      if (j != 2) freeRate += options.jointGains[j] * s.sigmaGradientQ[j] * s.sigmaGradientQ[j];
    }
    EXPECT_NEAR(s.armDecreaseRate, freeRate, 1e-12 * freeRate);

    // The limited Eq. 36 step itself (ws.armStep), before the check reshapes or shortens it.
    State moved = state;
    moved.q += ws.armStep * period;
    const double decrease = sigma - sigmaOf(model, moved);
    EXPECT_GT(decrease, 0.0);
    const double mismatch = std::abs(decrease / (freeRate * period) - 1.0);
    EXPECT_LT(mismatch, 1e-2);
    if (previousMismatch > 0.0) {
      EXPECT_NEAR(previousMismatch / mismatch, 10.0, 2.0) << "the mismatch is not O(Δt)";
    }
    previousMismatch = mismatch;
  }
}

TEST(AvoidanceArm, JointAtALimitDoesNotMoveFurtherOut) {
  const Model& model = test_support::paperRobot();
  const State state = paperCase3(model);
  Parameters options = test_support::paperParameters();
  AvoidanceWorkspace ws = makeAvoidanceWorkspace(model);
  const Suggestion& atLower = suggestAvoidance(model, options, state, ws);
  ASSERT_GT(atLower.sigmaGradientQ[2], 0.0)
      << "q0's joint 3 should be pushed below its lower limit";
  EXPECT_EQ(atLower.jointRates[2], 0.0);
  EXPECT_NE(atLower.jointRates[0], 0.0);

  // Joint 1 is pushed upward at q0: put its upper limit there.
  ModelDescription description = model.description();
  ASSERT_LT(atLower.sigmaGradientQ[0], 0.0);
  description.joints[0].upperLimit = state.q[0];
  const Model limited(description);
  AvoidanceWorkspace limitedWs = makeAvoidanceWorkspace(limited);
  const Suggestion& atUpper = suggestAvoidance(limited, options, state, limitedWs);
  EXPECT_EQ(atUpper.jointRates[0], 0.0);
  EXPECT_EQ(atUpper.jointRates[2], 0.0);
  EXPECT_NE(atUpper.jointRates[1], 0.0);
}

// Rates within the velocity limits and positions within the position limits after one
// period, on random models with finite rate limits and strong gains, moving states.
TEST(AvoidanceArm, RatesAndPositionsStayWithinLimits) {
  Rng rng(4102);
  for (int c = 0; c < 200; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    ModelDescription description = randomModel(rng).description();
    for (ArmJoint& joint : description.joints) joint.velocityLimit = uniform(rng, 0.2, 2.0);
    const Model model(description);
    Parameters options = defaultParameters(model);
    for (double& gain : options.jointGains) gain = std::pow(10.0, uniform(rng, -6.0, -1.0));
    options.margins = {1e9, -1e9};              // every state inside the band
    options.terrain.tractionCoefficient = 1e9;  // and never short of traction
    State state = randomMovingState(model, rng);
    for (int j = 0; j < model.jointCount(); ++j) {
      const ArmJoint& joint = model.joints()[j];
      if (c % 4 == 0)
        state.q[j] = uniform(rng, 0.0, 1.0) < 0.5 ? joint.lowerLimit : joint.upperLimit;
      state.qd[j] = uniform(rng, -0.5, 0.5) * joint.velocityLimit;
    }
    options.scheme = AvoidanceScheme::ArmAdjustment;
    options.period = uniform(rng, 1e-3, 1e-2);
    AvoidanceWorkspace ws = makeAvoidanceWorkspace(model);
    const Suggestion& s = suggestAvoidance(model, options, state, ws);
    ASSERT_EQ(s.action, AvoidanceAction::AdjustArm);
    State next = makeState(model);
    advanceState(model, options, state, s, next);
    for (int j = 0; j < model.jointCount(); ++j) {
      const ArmJoint& joint = model.joints()[j];
      // The sum is formed again here: a few ulps of rounding above a limit the step meets exactly.
      EXPECT_LE(std::abs(state.qd[j] + s.jointRates[j]), joint.velocityLimit * (1.0 + 1e-15))
          << "joint " << j;
      EXPECT_GE(next.q[j], joint.lowerLimit) << "joint " << j;
      EXPECT_LE(next.q[j], joint.upperLimit) << "joint " << j;
      // Eq. 36's direction where no limit binds: the rate opposes the gradient.
      EXPECT_LE(s.jointRates[j] * s.sigmaGradientQ[j], 0.0) << "joint " << j;
    }
  }
}

// Algorithm 1's branches on the paper robot.
TEST(AvoidanceAlgorithm, BelowTom2NothingMoves) {
  const Model& model = test_support::paperRobot();
  Parameters relaxed = test_support::paperParameters();
  relaxed.margins.tom2 = -400.0;  // case 3's TOM_max, −413 N·m, is now below TOM_2
  const State state = paperCase3(model);
  for (const AvoidanceScheme scheme :
       {AvoidanceScheme::None, AvoidanceScheme::ArmAdjustment, AvoidanceScheme::ArmAndPlatform}) {
    SCOPED_TRACE(toString(scheme));
    Parameters options = relaxed;
    options.scheme = scheme;
    AvoidanceWorkspace ws = makeAvoidanceWorkspace(model);
    const Suggestion& s = suggestAvoidance(model, options, state, ws);
    EXPECT_EQ(s.status, TipOverStatus::Safe);
    EXPECT_EQ(s.action, AvoidanceAction::Continue);
    EXPECT_EQ(s.reason, AvoidanceReason::MarginAboveTom2);
    EXPECT_TRUE(s.jointRates.isZero(0.0));
    EXPECT_TRUE(s.platformVelocityChange.isZero(0.0));
    // Nothing changes over the period (the arm is at rest, the platform drives straight).
    EXPECT_EQ(s.expectedSigma, s.sigma);
    EXPECT_EQ(s.expectedTomMax, s.tomMax);
  }
}

TEST(AvoidanceAlgorithm, PastTom1Stops) {
  const Model& model = test_support::paperRobot();
  State state = paperCase3(model);
  // A 600 N push forward (frame M) on the tool, about 1.1 m above the ground: ~660 N·m more
  // about the front axis, whose margin is 413 N·m.
  const Pose tool = armPoses(model, state.q).tool;
  state.toolWrench.head<3>() = tool.rotation.transpose() * Vec3(600.0, 0.0, 0.0);
  ASSERT_GT(tool.translation.z(), 1.0);
  AvoidanceWorkspace ws = makeAvoidanceWorkspace(model);
  const Suggestion& s = suggestAvoidance(model, test_support::paperParameters(), state, ws);
  EXPECT_GT(s.tomMax, test_support::paperParameters().margins.tom1);
  EXPECT_EQ(s.status, TipOverStatus::Stop);
  EXPECT_EQ(s.action, AvoidanceAction::Stop);
  EXPECT_EQ(s.reason, AvoidanceReason::PastTom1);
  EXPECT_TRUE(s.jointRates.isZero(0.0));
  EXPECT_TRUE(s.platformVelocityChange.isZero(0.0));
}

TEST(AvoidanceAlgorithm, LackingTractionStopsFirst) {
  const Model& model = test_support::paperRobot();
  State state = paperCase3(model);
  // 8 m/s² forward needs m·a ≈ 1650 N of traction; the ground gives 0.7 · W ≈ 1410 N.
  state.platform.acceleration.x() = 8.0;
  const double mass = totalMass(bodiesInM(model, state.q, state.payload));
  ASSERT_GT(mass * 8.0,
            test_support::paperParameters().terrain.tractionCoefficient * mass * kGravity);
  AvoidanceWorkspace ws = makeAvoidanceWorkspace(model);
  const Suggestion& s = suggestAvoidance(model, test_support::paperParameters(), state, ws);
  EXPECT_EQ(s.status, TipOverStatus::Stop);
  EXPECT_EQ(s.action, AvoidanceAction::Stop);
  EXPECT_EQ(s.reason, AvoidanceReason::TractionLacking);
  EXPECT_TRUE(s.jointRates.isZero(0.0));
  EXPECT_TRUE(s.platformVelocityChange.isZero(0.0));
}

// The paper robot with every joint's range squeezed to ±`halfRange` around case 3's q0
// (joint 3 keeps its lower limit at q0), so that the arm soon runs out of room.
Model squeezedPaperRobot(const Model& model, double halfRange) {
  ModelDescription squeezed = model.description();
  const State state = paperCase3(model);
  for (int j = 0; j < model.jointCount(); ++j) {
    ArmJoint& joint = squeezed.joints[j];
    joint.lowerLimit = std::max(joint.lowerLimit, state.q[j] - halfRange);
    joint.upperLimit = std::min(joint.upperLimit, state.q[j] + halfRange);
  }
  return Model(squeezed);
}

TEST(AvoidanceSchemes, EachSchemeMovesWhatItMay) {
  const Model& model = test_support::paperRobot();
  const State state = paperCase3(model);
  AvoidanceWorkspace ws = makeAvoidanceWorkspace(model);
  Parameters options = test_support::paperParameters();
  options.sequential = true;  // Algorithm 1 read strictly sequentially

  options.scheme = AvoidanceScheme::None;
  const Suggestion held = suggestAvoidance(model, options, state, ws);
  EXPECT_EQ(held.status, TipOverStatus::Avoiding);
  EXPECT_EQ(held.action, AvoidanceAction::Continue);
  EXPECT_EQ(held.reason, AvoidanceReason::SchemeHoldsArm);
  EXPECT_TRUE(held.jointRates.isZero(0.0));
  EXPECT_TRUE(held.platformVelocityChange.isZero(0.0));

  // At q0 the arm can still lower σ: schemes 2 and 3 both adjust the arm only.
  for (const AvoidanceScheme scheme :
       {AvoidanceScheme::ArmAdjustment, AvoidanceScheme::ArmAndPlatform}) {
    SCOPED_TRACE(toString(scheme));
    options.scheme = scheme;
    const Suggestion& s = suggestAvoidance(model, options, state, ws);
    EXPECT_FALSE(s.armOptimal);
    EXPECT_EQ(s.action, AvoidanceAction::AdjustArm);
    EXPECT_EQ(s.reason, AvoidanceReason::ArmNotOptimal);
    EXPECT_FALSE(s.jointRates.isZero(0.0));
    EXPECT_TRUE(s.platformVelocityChange.isZero(0.0));
  }

  // With no room left for the arm (range zero), scheme 2 keeps to the arm and scheme 3
  // changes the platform's velocity instead.
  const Model pinned = squeezedPaperRobot(model, 0.0);
  AvoidanceWorkspace pinnedWs = makeAvoidanceWorkspace(pinned);
  options.scheme = AvoidanceScheme::ArmAdjustment;
  const Suggestion armOnly = suggestAvoidance(pinned, options, state, pinnedWs);
  EXPECT_TRUE(armOnly.armOptimal);
  EXPECT_EQ(armOnly.action, AvoidanceAction::AdjustArm);
  EXPECT_EQ(armOnly.reason, AvoidanceReason::ArmOptimalSchemeHoldsPlatform);
  EXPECT_TRUE(armOnly.platformVelocityChange.isZero(0.0));

  options.scheme = AvoidanceScheme::ArmAndPlatform;
  const Suggestion& platform = suggestAvoidance(pinned, options, state, pinnedWs);
  EXPECT_TRUE(platform.armOptimal);
  EXPECT_EQ(platform.action, AvoidanceAction::AdjustPlatform);
  EXPECT_EQ(platform.reason, AvoidanceReason::ArmOptimal);
  EXPECT_TRUE(platform.jointRates.isZero(0.0));
  EXPECT_FALSE(platform.platformVelocityChange.isZero(0.0));
  EXPECT_LT(platform.expectedSigma, platform.sigma);
}

// The platform's step on the paper robot: a sane acceleration, the one that brings the ZMP
// to the polygon's centroid. For a translation a of a robot otherwise at rest the ZMP moves
// by −(c_z/g)·a from the COM's ground projection, so the balancing acceleration is
// a = g·(c_xy − centroid)/c_z, c the system COM from the reference. The step solves the
// same balance with the yaw acceleration free and a regularisation of (k_m Δt)⁻¹ against
// JᵀJ ≈ 1e10, so it meets the closed form to better than 1e-3.
// Algorithm 1 read sequentially, the platform free in v_x, v_y and ω_z and no acceleration
// limit: the platform step of Eq. 36 alone.
Parameters freePlatform() {
  Parameters options = test_support::paperParameters();
  options.sequential = true;
  options.platformStepAxes = PlatformStepAxes::All;
  options.platformAccelerationLimit = Vec3::Constant(1e3);
  return options;
}

TEST(AvoidancePlatform, StepAcceleratesTowardsTheBalancedZmp) {
  const Model& model = test_support::paperRobot();
  const Model pinned = squeezedPaperRobot(model, 0.0);
  const State state = paperCase3(pinned);
  AvoidanceWorkspace ws = makeAvoidanceWorkspace(pinned);
  const Suggestion& s = suggestAvoidance(pinned, freePlatform(), state, ws);
  ASSERT_EQ(s.action, AvoidanceAction::AdjustPlatform);

  const Vec3 com = centerOfMass(bodiesInM(pinned, state.q, state.payload));
  const Vec2 balancing = kGravity * (com.head<2>() - areaCentroid(pinned.polygon())) / com.z();
  EXPECT_TRUE(allNear(balancing, s.platformAcceleration.head<2>(), 1e-3 * balancing.norm()));
  EXPECT_LT(std::abs(s.platformAcceleration.z()), 0.05);
  EXPECT_LT(s.expectedSigma, 1e-3 * s.sigma);
}

TEST(AvoidancePlatform, VelocityStaysWithinItsLimits) {
  const Model& model = test_support::paperRobot();
  const Model pinned = squeezedPaperRobot(model, 0.0);
  State state = paperCase3(pinned);
  // The balancing step asks for +1.4 m/s² forward and +0.5 m/s² to the left; start just
  // short of both limits.
  const Parameters options = freePlatform();
  state.platform.velocity << options.platformVelocityMax.x() - 1e-4,
      options.platformVelocityMax.y() - 1e-4, 0.0;
  AvoidanceWorkspace ws = makeAvoidanceWorkspace(pinned);
  const Suggestion& s = suggestAvoidance(pinned, options, state, ws);
  ASSERT_EQ(s.action, AvoidanceAction::AdjustPlatform);
  State next = makeState(pinned);
  advanceState(pinned, options, state, s, next);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LE(next.platform.velocity[k], options.platformVelocityMax[k]) << k;
    EXPECT_GE(next.platform.velocity[k], options.platformVelocityMin[k]) << k;
  }
  EXPECT_EQ(next.platform.velocity.x(), options.platformVelocityMax.x());
  EXPECT_EQ(next.platform.velocity.y(), options.platformVelocityMax.y());
}

// A closed loop of scheme 3 on the squeezed robot: the arm moves first, runs into its
// limits, and then, and only then, the platform's velocity changes.
TEST(AvoidanceSchemes, ArmFirstThenPlatformOnceTheArmIsOptimal) {
  const Model& model = test_support::paperRobot();
  const Model squeezed = squeezedPaperRobot(model, 0.02);
  const State start = paperCase3(squeezed);
  State state = start;
  State next = makeState(squeezed);
  Parameters options = test_support::paperParameters();
  options.sequential = true;  // Algorithm 1 read strictly sequentially
  AvoidanceWorkspace ws = makeAvoidanceWorkspace(squeezed);

  int switchStep = -1;
  for (int step = 0; step < 20000 && switchStep < 0; ++step) {
    const Suggestion& s = suggestAvoidance(squeezed, options, state, ws);
    ASSERT_EQ(s.status, TipOverStatus::Avoiding) << "step " << step;
    if (s.action == AvoidanceAction::AdjustPlatform) {
      switchStep = step;
      // Every joint that could still lower σ noticeably is too close to the limit it is
      // pushed to for the full Eq. 36 step, k·|∂σ/∂q|·Δt.
      for (int j = 0; j < squeezed.jointCount(); ++j) {
        const ArmJoint& joint = squeezed.joints()[j];
        const double gradient = s.sigmaGradientQ[j];
        const double gain = options.jointGains[j];
        const double room =
            gradient > 0.0 ? state.q[j] - joint.lowerLimit : joint.upperLimit - state.q[j];
        const bool blocked = room < gain * std::abs(gradient) * options.period;
        const bool negligible = gain * gradient * gradient < options.armOptimalRate * s.sigma;
        EXPECT_TRUE(blocked || negligible) << "joint " << j << " step " << step;
      }
      EXPECT_LT(s.sigma, sigmaOf(squeezed, start));
      EXPECT_LT(s.expectedSigma, s.sigma);
      break;
    }
    ASSERT_EQ(s.action, AvoidanceAction::AdjustArm) << "step " << step;
    advanceState(squeezed, options, state, s, next);
    state.q = next.q;  // the task holds the arm: its rates and accelerations stay zero
  }
  EXPECT_GT(switchStep, 0) << "the arm never reached its optimal configuration";
}

TEST(AvoidanceWorkspaceUse, SuggestingAllocatesNothing) {
  if (!test_support::allocationCountingAvailable())
    GTEST_SKIP() << "allocation counting needs glibc and no AddressSanitizer";
  const Model& model = test_support::paperRobot();
  const Model pinned = squeezedPaperRobot(model, 0.0);
  const State state = paperCase3(model);
  Parameters options = test_support::paperParameters();
  options.sequential = true;  // Algorithm 1 read strictly sequentially
  AvoidanceWorkspace ws = makeAvoidanceWorkspace(model);
  AvoidanceWorkspace pinnedWs = makeAvoidanceWorkspace(pinned);
  State next = makeState(model);
  long allocated = 0;
  {
    const test_support::AllocationCount allocations;
    const Suggestion& arm = suggestAvoidance(model, options, state, ws);
    advanceState(model, options, state, arm, next);
    const Suggestion& platform = suggestAvoidance(pinned, options, state, pinnedWs);
    allocated = allocations.count();
    EXPECT_EQ(arm.action, AvoidanceAction::AdjustArm);
    EXPECT_EQ(platform.action, AvoidanceAction::AdjustPlatform);
  }
  EXPECT_EQ(allocated, 0);
}

// expectedSigma and expectedTomMax are a full evaluation of the state one period on, here
// built by hand from the suggestion.
TEST(AvoidanceAlgorithm, ExpectedValuesAreTheStateOnePeriodOn) {
  const Model& model = test_support::paperRobot();
  State moving = paperCase3(model);
  moving.platform.velocity.z() = 0.2;
  moving.platform.acceleration.x() = 0.3;
  moving.slope = 0.05;
  State armMoving = moving;
  armMoving.qd << 0.1, 0.0, 0.2, 0.0, -0.1, 0.0;
  const Model pinned = squeezedPaperRobot(model, 0.0);
  const std::vector<std::pair<const Model*, State>> cases = {{&model, armMoving},
                                                             {&pinned, moving}};
  for (const auto& [robot, state] : cases) {
    Parameters options = test_support::paperParameters();
    AvoidanceWorkspace ws = makeAvoidanceWorkspace(*robot);
    const Suggestion& s = suggestAvoidance(*robot, options, state, ws);
    SCOPED_TRACE(toString(s.action));
    const double dt = options.period;
    State next = state;
    next.qd = state.qd + s.jointRates;
    next.q = state.q + next.qd * dt;
    next.platform.velocity =
        state.platform.velocity + state.platform.acceleration * dt + s.platformVelocityChange;
    next.platform.acceleration = state.platform.acceleration + s.platformVelocityChange / dt;
    next.heading = state.heading + state.platform.velocity.z() * dt;
    Workspace evaluation = makeWorkspace(*robot);
    const Report& report = evaluate(*robot, options, next, evaluation);
    EXPECT_NEAR(s.expectedSigma, report.sigma, 1e-9 * report.sigma);
    EXPECT_NEAR(s.expectedTomMax, report.tomMax, 1e-9 * std::abs(report.tomMax));
  }
}

}  // namespace
}  // namespace tipover::test
