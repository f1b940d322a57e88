// computeArmLoadsReusing, which recomputes only the bodies whose motion changed since its last
// call, against a second computation from scratch (computeArmKinematics and
// computeArmBaseWrench in a new workspace): the same numbers, bit for bit, along sequences of
// probes that move one input at a time, as the avoidance's gradients and the simulator's
// shaping do, with full evaluations in the same workspace in between.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "support/paper_robot.hpp"
#include "support/random_cases.hpp"
#include "support/random_model.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover {
namespace {

using test::Rng;

void expectSameVectors(const std::vector<Vec3>& reused, const std::vector<Vec3>& fresh,
                       const char* name) {
  ASSERT_EQ(reused.size(), fresh.size()) << name;
  for (std::size_t i = 0; i < reused.size(); ++i)
    EXPECT_EQ(reused[i], fresh[i]) << name << " of body " << i;
}

// The reused workspace's arm loads at `state` against a new workspace's.
void expectAsFromScratch(const Model& model, const State& state, Workspace& reused) {
  computeArmLoadsReusing(model, state, reused);
  Workspace fresh = makeWorkspace(model);
  computeArmKinematics(model, state, fresh);
  computeArmBaseWrench(model, state, fresh);
  expectSameVectors(reused.omega, fresh.omega, "omega");
  expectSameVectors(reused.omegaDot, fresh.omegaDot, "omegaDot");
  expectSameVectors(reused.accelMinusG, fresh.accelMinusG, "accelMinusG");
  expectSameVectors(reused.jointForce, fresh.jointForce, "jointForce");
  expectSameVectors(reused.jointMoment, fresh.jointMoment, "jointMoment");
  expectSameVectors(reused.subtreeMassMoment, fresh.subtreeMassMoment, "subtreeMassMoment");
  EXPECT_EQ(reused.report.baseForce, fresh.report.baseForce);
  EXPECT_EQ(reused.report.baseMoment, fresh.report.baseMoment);
  EXPECT_EQ(reused.report.jointTorque, fresh.report.jointTorque);
}

// Each input changed alone from `base` and put back, then a new random state, then `base`
// with a full evaluation of another state in the same workspace before it.
void checkProbeSequence(const Model& model, const State& base, Rng& rng) {
  Workspace reused = makeWorkspace(model);
  expectAsFromScratch(model, base, reused);
  expectAsFromScratch(model, base, reused);  // nothing changed: every body kept
  std::vector<std::function<void(State&)>> probes;
  for (int j = 0; j < model.jointCount(); ++j) {
    probes.push_back([j](State& s) { s.q[j] += 1e-5; });
    probes.push_back([j](State& s) { s.qd[j] -= 1e-3; });
    probes.push_back([j](State& s) { s.qdd[j] += 1.0; });
  }
  for (int k = 0; k < 3; ++k) {
    probes.push_back([k](State& s) { s.platform.velocity[k] += 0.01; });
    probes.push_back([k](State& s) { s.platform.acceleration[k] -= 1.0; });
  }
  probes.push_back([](State& s) { s.slope += 0.01; });
  probes.push_back([](State& s) { s.heading -= 0.2; });
  probes.push_back([](State& s) { s.payload.mass += 0.5; });
  probes.push_back([](State& s) { s.toolWrench[2] += 3.0; });
  for (std::size_t p = 0; p < probes.size(); ++p) {
    SCOPED_TRACE("probe " + std::to_string(p));
    State probe = base;
    probes[p](probe);
    expectAsFromScratch(model, probe, reused);
    expectAsFromScratch(model, base, reused);
  }
  const State other = test::randomMovingState(model, rng);
  expectAsFromScratch(model, other, reused);
  // A full evaluation between two reusing ones, at a state the reusing one cannot tell apart
  // from its last by q alone: its motion is in the workspace but not recorded as reusable.
  State faster = other;
  faster.qd[0] += 0.1;
  computeArmKinematics(model, faster, reused);
  computeArmBaseWrench(model, faster, reused);
  expectAsFromScratch(model, other, reused);
}

TEST(ReusedEvaluation, RandomSerialArmsAsFromScratch) {
  test::forEachRandomCase(71, 40, [](Rng& rng) {
    const Model model = test::randomModel(rng);
    checkProbeSequence(model, test::randomMovingState(model, rng), rng);
  });
}

TEST(ReusedEvaluation, PaperRobotAsFromScratch) {
  Rng rng(72);
  const Model& model = test_support::paperRobot();
  for (int c = 0; c < 5; ++c) checkProbeSequence(model, test::randomMovingState(model, rng), rng);
}

// A tree: two arms on a torso, mimic fingers (a probe of a leader moves its mimics too).
TEST(ReusedEvaluation, DualArmTreeAsFromScratch) {
  LoadOptions options;
  options.urdfPath = std::string(TIPOVER_TEST_MODELS_DIR) + "/trees/dual_arm.urdf";
  const LoadedRobot robot = loadRobot(options);
  ASSERT_GT(robot.model.mimics().size(), 0u);
  Rng rng(73);
  for (int c = 0; c < 3; ++c)
    checkProbeSequence(robot.model, test::randomMovingState(robot.model, rng), rng);
}

}  // namespace
}  // namespace tipover
