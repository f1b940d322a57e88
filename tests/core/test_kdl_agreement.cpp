// Our Newton–Euler recursion against orocos KDL's ChainIdSolver_RNE (a second, independent
// implementation, Featherstone's formulation) on a static platform: the arm's joint torques
// and the wrench it exerts on the platform, for random states of the paper robot and of
// random arms (revolute and prismatic joints, rotated joint frames, payload, tool wrench).
//
// KDL's base cannot move, so the platform is at rest; the slope still turns gravity in M.
// KDL returns joint torques only: six massless virtual joints at the chain's root (see
// bench/kdl_arm.hpp) turn the base wrench into torques KDL reports.
#include <gtest/gtest.h>

#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <string>
#include <vector>

#include "support/kdl_arm.hpp"
#include "support/paper_robot.hpp"
#include "support/random_model.hpp"
#include "support/reference.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/core/sweep.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover {
namespace {

constexpr double kRelativeTolerance = 1e-9;

struct KdlResult {
  Vec3 platformForceOnArm;   // frame R
  Vec3 platformMomentOnArm;  // about O_R, frame R
  Eigen::VectorXd jointTorques;
};

KdlResult kdlInverseDynamics(const Model& model, const State& state, const Vec3& gravity) {
  const KDL::Chain chain = kdlArmChain(model, state.payload, true);
  const unsigned joints = chain.getNrOfJoints();
  KDL::JntArray q(joints), qd(joints), qdd(joints), torques(joints);
  for (int i = 0; i < model.jointCount(); ++i) {
    q(kKdlVirtualBaseJoints + i) = state.q[i];
    qd(kKdlVirtualBaseJoints + i) = state.qd[i];
    qdd(kKdlVirtualBaseJoints + i) = state.qdd[i];
  }
  KDL::ChainIdSolver_RNE solver(chain, kdlVector(gravity));
  const int status =
      solver.CartToJnt(q, qd, qdd, kdlExternalWrenches(chain, model, state.toolWrench), torques);
  EXPECT_GE(status, 0) << "KDL's RNE failed";
  KdlResult result;
  result.platformForceOnArm = torques.data.segment<3>(0);
  result.platformMomentOnArm = torques.data.segment<3>(3);
  result.jointTorques = torques.data.tail(model.jointCount());
  return result;
}

void expectRelativelyClose(const Eigen::VectorXd& kdl, const Eigen::VectorXd& ours,
                           const std::string& what) {
  EXPECT_LE((kdl - ours).norm(), kRelativeTolerance * ours.norm())
      << what << "\n  KDL:  " << kdl.transpose() << "\n  ours: " << ours.transpose();
}

void expectAgreement(const Model& model, State state, const std::string& label) {
  state.platform = PlatformMotion{};
  Workspace ws = makeWorkspace(model);
  computeArmKinematics(model, state, ws);
  computeArmBaseWrench(model, state, ws);
  const KdlResult kdl = kdlInverseDynamics(model, state, ws.gravity);

  // KDL gives what the platform exerts on the arm; the report holds the arm on the platform.
  expectRelativelyClose(kdl.platformForceOnArm, -ws.report.baseForce, label + ": base force");
  expectRelativelyClose(kdl.platformMomentOnArm, -ws.report.baseMoment, label + ": base moment");
  // The report's joint torques (evaluate's, the moment or force along each joint axis).
  const Eigen::VectorXd ours =
      Eigen::Map<const Eigen::VectorXd>(ws.report.jointTorque.data(), model.jointCount());
  expectRelativelyClose(kdl.jointTorques, ours, label + ": joint torques");
}

TEST(KdlAgreement, PaperRobotOnAStaticPlatform) {
  const std::string urdf = builtinModelUrdf("paper-wmm");
  ASSERT_FALSE(urdf.empty()) << "the built-in model paper-wmm was not found";
  LoadOptions options;
  options.urdfPath = urdf;
  const Model model = loadRobot(options).model;
  test::Rng rng(2019);
  for (int trial = 0; trial < 200; ++trial) {
    expectAgreement(model, test::randomMovingState(model, rng),
                    "paper-wmm, trial " + std::to_string(trial));
  }
}

TEST(KdlAgreement, RandomArmsOnAStaticPlatform) {
  test::Rng rng(1905);
  for (int trial = 0; trial < 100; ++trial) {
    const Model model = test::randomModel(rng);
    expectAgreement(model, test::randomMovingState(model, rng),
                    "random arm, trial " + std::to_string(trial));
  }
}

// A map's joint torques (sweep.hpp) are KDL's, cell by cell, along the payload and the slope.
TEST(KdlAgreement, MapCellTorques) {
  const Model& model = test_support::paperRobot();
  test::Rng rng(1010);
  for (int trial = 0; trial < 20; ++trial) {
    SweepSpec spec;
    spec.base = test::randomMovingState(model, rng);
    spec.base.platform = PlatformMotion{};
    spec.axes = {{SweepParameter::PayloadMass, -1, {0.0, 4.0, 15.0}},
                 {SweepParameter::Slope, -1, {0.0, 0.2, 0.5}}};
    SweepResult result = makeSweepResult(model.jointCount(), false, 0, cellCount(spec));
    ASSERT_TRUE(runSweep(model, test_support::paperParameters(), spec, 1, result));
    SweepWorkspace ws(model, spec);
    for (long c = 0; c < result.count; ++c) {
      ASSERT_TRUE(cellState(model, spec, c, ws, ws.state));
      const KdlResult kdl =
          kdlInverseDynamics(model, ws.state, test::gravityInM(ws.state.slope, ws.state.heading));
      expectRelativelyClose(kdl.jointTorques, result.torque.col(c),
                            "trial " + std::to_string(trial) + ", cell " + std::to_string(c));
    }
  }
}

}  // namespace
}  // namespace tipover
