// Joint torques (Report::jointTorque) against two truths that share no code with the
// Newton–Euler pass: at rest, virtual work (τ_i = ∂V/∂q_i, with V = −Σ m g·c the potential
// of the tests' own forward kinematics, differentiated numerically); moving, the d'Alembert
// sum over the bodies outboard of each joint, about its axis, with the bodies' accelerations
// by finite differences of the same kinematics. KDL's solver checks them on a static
// platform (test_kdl_agreement).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/checks.hpp"
#include "support/random_model.hpp"
#include "support/reference.hpp"
#include "tipover/core/evaluate.hpp"

namespace tipover::test {
namespace {

constexpr int kCases = 300;
// 5-point stencil on q (rad or m): truncation h⁴/30·|V⁽⁵⁾| ≈ 1e-10 N·m, rounding
// ≈ ε |V| / h ≈ 1e-9 N·m for |V| ≲ 5e3 J.
constexpr double kPositionStep = 1e-3;
// Relative to loadScale, as in test_dynamics (the same finite-difference error budget).
constexpr double kFiniteDifferenceTolerance = 1e-8;

std::vector<double> reportedTorques(const Model& model, const State& state) {
  Workspace ws = makeWorkspace(model);
  return evaluate(model, Parameters{}, state, ws).jointTorque;
}

void expectVirtualWork(const Model& model, State state) {
  state.toolWrench.setZero();
  const Vec3 gravity = gravityInM(state.slope, state.heading);
  std::vector<double> expected(static_cast<std::size_t>(model.jointCount()));
  for (int i = 0; i < model.jointCount(); ++i) {
    const auto at = [&](double offset) {
      Eigen::VectorXd q = state.q;
      q[i] += offset;
      return potentialEnergy(model, q, state.payload, gravity);
    };
    const double h = kPositionStep;
    expected[static_cast<std::size_t>(i)] =
        (at(-2 * h) - 8 * at(-h) + 8 * at(h) - at(2 * h)) / (12 * h);  // τ·δq = δV
  }
  const std::vector<BodyMotion> still(bodiesInM(model, state.q, state.payload).size());
  const double tolerance = kFiniteDifferenceTolerance * loadScale(model, state, still);
  EXPECT_TRUE(allNear(expected, reportedTorques(model, state), tolerance));
}

TEST(JointTorques, VirtualWorkAtRestOnRandomArms) {
  Rng rng(88);
  for (int c = 0; c < kCases; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const Model model = randomModel(rng);
    expectVirtualWork(model, randomStateAtRestOnASlope(model, rng));
  }
}

// τ_i = −(loads of bodies i..n, payload and tool wrench about joint i's origin) · z_i for a
// revolute joint, −(their force) · z_i for a prismatic one: what the joint must supply.
TEST(JointTorques, DAlembertSumOnAMovingPlatform) {
  Rng rng(89);
  for (int c = 0; c < kCases; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const Model model = randomModel(rng);
    const State state = randomMovingState(model, rng);
    constexpr double kStep = 5e-4;  // s, as test_dynamics
    const std::vector<BodyMotion> motions = motionsByFiniteDifferences(model, state, kStep);
    const std::vector<BodyInM> bodies = bodiesInM(model, state.q, state.payload);
    const ArmPoses poses = armPoses(model, state.q);
    const Vec3 gravity = gravityInM(state.slope, state.heading);
    std::vector<double> expected;
    for (int i = 0; i < model.jointCount(); ++i) {
      const Pose& frame = poses.body[static_cast<std::size_t>(i) + 1];
      const Vec3 axis = frame.rotation * model.joints()[i].axis.normalized();
      Wrench loads = toolWrenchAbout(poses.tool, state.toolWrench, frame.translation);
      for (std::size_t k = static_cast<std::size_t>(i) + 2; k < bodies.size(); ++k) {
        const Wrench body = bodyLoadsAbout(bodies[k], motions[k], gravity, frame.translation);
        loads.force += body.force;
        loads.moment += body.moment;
      }
      const bool revolute = model.joints()[i].type == JointType::Revolute;
      expected.push_back(-(revolute ? loads.moment : loads.force).dot(axis));
    }
    const double tolerance = kFiniteDifferenceTolerance * loadScale(model, state, motions);
    EXPECT_TRUE(allNear(expected, reportedTorques(model, state), tolerance));
  }
}

}  // namespace
}  // namespace tipover::test
