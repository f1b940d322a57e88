// The tree robot's Newton–Euler pass against orocos KDL's TreeIdSolver_RNE (a second,
// independent implementation) on a static platform: every joint torque and the wrench on the
// platform (through six virtual base joints, tests/support/kdl_arm.hpp), for random states
// with both tools loaded.
// KDL knows no mimic: there a mimic is a joint of its own, moved as its leader says, and its
// torque reaches the leader by virtual work (τ_leader += multiplier · τ_mimic).
#include <kdl/jntarray.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>

#include "loader_test_support.hpp"
#include "support/kdl_arm.hpp"
#include "support/random_model.hpp"
#include "tipover/core/evaluate.hpp"

namespace tipover::loader_test {
namespace {

constexpr double kRelativeTolerance = 1e-9;

TEST(DualArmKdl, TorquesAndBaseWrenchEqualKdlTreeRne) {
  const Model model = load(testModel("trees/dual_arm.urdf")).model;
  test::Rng rng(17);
  Workspace ws = makeWorkspace(model);
  for (int trial = 0; trial < 200; ++trial) {
    State state = test::randomMovingState(model, rng);
    state.platform = PlatformMotion{};
    // Both arms loaded: each tool's payload and wrench (randomMovingState gives both).
    computeArmKinematics(model, state, ws);
    computeArmBaseWrench(model, state, ws);

    std::vector<Payload> payloads{state.payload};
    payloads.insert(payloads.end(), state.otherPayloads.begin(), state.otherPayloads.end());
    const KDL::Tree tree = kdlArmTree(model, payloads);
    const unsigned joints = tree.getNrOfJoints();
    KDL::JntArray q(joints), qd(joints), qdd(joints), torques(joints);
    const auto indexOf = [&](int k) {
      return tree.getSegment(kdlSegmentName(model, k))->second.q_nr;
    };
    for (int k = 0; k < model.treeJointCount(); ++k) {
      const Model::AxisAlignedJoint& source = model.axisAlignedJoints()[k];
      q(indexOf(k)) = source.multiplier * state.q[source.stateJoint] + source.qOffset;
      qd(indexOf(k)) = source.multiplier * state.qd[source.stateJoint];
      qdd(indexOf(k)) = source.multiplier * state.qdd[source.stateJoint];
    }
    KDL::WrenchMap external;
    for (int t = 0; t < model.toolCount(); ++t) {
      const Vec6& wrench = toolWrenchAt(state, t);
      const std::string& segment =
          kdlSegmentName(model, model.tools()[static_cast<std::size_t>(t)].body);
      const KDL::Wrench onSegment = kdlToolWrench(model, t, wrench);
      external[segment] = external.count(segment) ? external[segment] + onSegment : onSegment;
    }
    KDL::TreeIdSolver_RNE solver(tree, kdlVector(ws.gravity));
    ASSERT_GE(solver.CartToJnt(q, qd, qdd, external, torques), 0) << "KDL's RNE failed";

    Eigen::VectorXd expected = Eigen::VectorXd::Zero(model.jointCount());
    for (int k = 0; k < model.treeJointCount(); ++k) {
      const Model::AxisAlignedJoint& source = model.axisAlignedJoints()[k];
      expected[source.stateJoint] += source.multiplier * torques(indexOf(k));
    }
    const Eigen::VectorXd ours =
        Eigen::Map<const Eigen::VectorXd>(ws.report.jointTorque.data(), model.jointCount());
    EXPECT_LE((expected - ours).norm(), kRelativeTolerance * ours.norm()) << trial;
    // The virtual base joints (KDL numbers them first): the platform's wrench on the arm.
    Eigen::Matrix<double, 6, 1> base;
    for (unsigned s = 0; s < kKdlVirtualBaseJoints; ++s) {
      const std::string name = s + 1 == kKdlVirtualBaseJoints ? model.armRootLink()
                                                              : "virtual_base_" + std::to_string(s);
      base[s] = torques(tree.getSegment(name)->second.q_nr);
    }
    Eigen::Matrix<double, 6, 1> report;
    report << -ws.report.baseForce, -ws.report.baseMoment;
    EXPECT_LE((base - report).norm(), kRelativeTolerance * report.norm()) << trial;
  }
}

}  // namespace
}  // namespace tipover::loader_test
