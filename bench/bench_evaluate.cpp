// Timings on the paper robot: a whole evaluation, the arm's Newton–Euler recursion alone
// (moving and static platform), and, with orocos KDL, KDL's RNE on the same arm; and a whole
// evaluation of the 25-joint tree robot of the tests (two arms, torso, head, mimic fingers).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/kdl_arm.hpp"
#include "support/paper_robot.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/core/state.hpp"
#include "tipover/loader/loader.hpp"

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

using tipover::test_support::paperRobot;

// Driving forward while turning on a 10° slope, every joint moving and accelerating.
tipover::State movingState(const tipover::Model& model) {
  tipover::State state = tipover::makeState(model);
  for (int i = 0; i < model.jointCount(); ++i) {
    const tipover::ArmJoint& joint = model.joints()[static_cast<std::size_t>(i)];
    state.q[i] = std::clamp(0.3 + 0.2 * i, joint.lowerLimit, joint.upperLimit);
    state.qd[i] = std::min(0.4 - 0.1 * i, 0.5 * joint.velocityLimit);
    state.qdd[i] = 0.8 - 0.25 * i;
  }
  state.platform.velocity = tipover::Vec3(0.3, 0.05, 0.4);
  state.platform.acceleration = tipover::Vec3(0.2, -0.1, 0.3);
  state.slope = 10.0 * kDegree;
  state.heading = 30.0 * kDegree;
  state.toolWrench << 5.0, -3.0, 10.0, 0.5, 0.2, -0.4;
  return state;
}

tipover::State staticBaseState(const tipover::Model& model) {
  tipover::State state = movingState(model);
  state.platform = tipover::PlatformMotion{};
  return state;
}

// The state and a copy with every joint 0.1 rad away, evaluated in turn: the workspace keeps the
// joint transforms of the last q and skips those that did not change, and a benchmark that
// evaluated one state over and over would time that shortcut, not an evaluation.
std::array<tipover::State, 2> alternatingStates(const tipover::Model& model,
                                                const tipover::State& state) {
  std::array<tipover::State, 2> states{state, state};
  for (int i = 0; i < model.jointCount(); ++i) {
    const tipover::ArmJoint& joint = model.joints()[static_cast<std::size_t>(i)];
    const double away = state.q[i] - 0.1 >= joint.lowerLimit ? -0.1 : 0.1;
    states[1].q[i] = std::clamp(state.q[i] + away, joint.lowerLimit, joint.upperLimit);
  }
  return states;
}

void BM_Evaluate(benchmark::State& bench) {
  const tipover::Model& model = paperRobot();
  const auto states = alternatingStates(model, movingState(model));
  const tipover::Parameters& parameters = tipover::test_support::paperParameters();
  tipover::Workspace ws = tipover::makeWorkspace(model);
  std::size_t turn = 0;
  for (auto _ : bench) {
    const tipover::State& state = states[turn ^= 1];
    const tipover::Report& report = tipover::evaluate(model, parameters, state, ws);
    benchmark::DoNotOptimize(&report);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Evaluate);

void BM_EvaluateDualArm(benchmark::State& bench) {
  tipover::LoadOptions options;
  options.urdfPath = std::string(TIPOVER_TEST_MODELS_DIR) + "/trees/dual_arm.urdf";
  const tipover::LoadedRobot robot = tipover::loadRobot(options);
  const auto states = alternatingStates(robot.model, movingState(robot.model));
  tipover::Workspace ws = tipover::makeWorkspace(robot.model);
  std::size_t turn = 0;
  for (auto _ : bench) {
    const tipover::State& state = states[turn ^= 1];
    const tipover::Report& report = tipover::evaluate(robot.model, robot.parameters, state, ws);
    benchmark::DoNotOptimize(&report);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_EvaluateDualArm);

void armBaseWrench(benchmark::State& bench, const tipover::State& given) {
  const tipover::Model& model = paperRobot();
  const auto states = alternatingStates(model, given);
  tipover::Workspace ws = tipover::makeWorkspace(model);
  std::size_t turn = 0;
  for (auto _ : bench) {
    const tipover::State& state = states[turn ^= 1];
    tipover::computeArmKinematics(model, state, ws);
    tipover::computeArmBaseWrench(model, state, ws);
    benchmark::DoNotOptimize(&ws.report);
    benchmark::ClobberMemory();
  }
}

void BM_ArmBaseWrench(benchmark::State& bench) { armBaseWrench(bench, movingState(paperRobot())); }
BENCHMARK(BM_ArmBaseWrench);

void BM_ArmBaseWrenchStaticBase(benchmark::State& bench) {
  armBaseWrench(bench, staticBaseState(paperRobot()));
}
BENCHMARK(BM_ArmBaseWrenchStaticBase);

// KDL's RNE on the same arm, platform static, gravity as our kinematics puts it in frame R.
// With the virtual base the joint arrays start with six zeros and the torques of those
// joints are the base wrench; without it KDL returns the arm's joint torques only.
void kdlRne(benchmark::State& bench, bool withVirtualBase) {
  const tipover::Model& model = paperRobot();
  const tipover::State state = staticBaseState(model);
  tipover::Workspace ws = tipover::makeWorkspace(model);
  tipover::computeArmKinematics(model, state, ws);

  const KDL::Chain chain = tipover::kdlArmChain(model, state.payload, withVirtualBase);
  const unsigned offset = withVirtualBase ? tipover::kKdlVirtualBaseJoints : 0;
  KDL::JntArray q(chain.getNrOfJoints()), qd(chain.getNrOfJoints()), qdd(chain.getNrOfJoints());
  for (int i = 0; i < model.jointCount(); ++i) {
    q(offset + i) = state.q[i];
    qd(offset + i) = state.qd[i];
    qdd(offset + i) = state.qdd[i];
  }
  const std::vector<KDL::Wrench> external =
      tipover::kdlExternalWrenches(chain, model, state.toolWrench);
  KDL::ChainIdSolver_RNE solver(chain, tipover::kdlVector(ws.gravity));
  KDL::JntArray torques(chain.getNrOfJoints());
  for (auto _ : bench) {
    if (solver.CartToJnt(q, qd, qdd, external, torques) < 0) bench.SkipWithError("KDL RNE failed");
    benchmark::DoNotOptimize(torques.data.data());
    benchmark::ClobberMemory();
  }
}

void BM_KdlBaseWrench(benchmark::State& bench) { kdlRne(bench, true); }
BENCHMARK(BM_KdlBaseWrench);

void BM_KdlJointTorques(benchmark::State& bench) { kdlRne(bench, false); }
BENCHMARK(BM_KdlJointTorques);

}  // namespace

BENCHMARK_MAIN();
