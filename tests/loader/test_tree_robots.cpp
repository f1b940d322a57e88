// Robots whose body is a kinematic tree (tests/models/trees): the state joints in their
// documented order, mimic joints following their leaders, the tool at the end of the longest
// arm, and the evaluation against truths that share no code with it: TOM against the
// independent d'Alembert sum of tests/support/reference (which moves every body, mimics
// included, from the description's plain data), and joint torques at rest against virtual
// work on the reference's potential energy. Mass and COM are checked against urdfdom's sums
// in test_shared_models.
#include "loader_test_support.hpp"
#include "support/random_model.hpp"
#include "support/reference.hpp"
#include "tipover/core/avoidance.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/core/margins.hpp"
#include "tipover/core/position_ik.hpp"

namespace tipover::loader_test {
namespace {

using test::allNear;

LoadedRobot dualArm() { return load(testModel("trees/dual_arm.urdf")); }

std::vector<std::string> stateJointNames(const Model& model) {
  std::vector<std::string> names;
  for (const ArmJoint& joint : model.joints()) names.push_back(joint.name);
  return names;
}

TEST(DualArm, EveryMovingJointButWheelsCastersAndMimicsIsAStateJointDepthFirst) {
  const LoadedRobot robot = dualArm();
  std::vector<std::string> expected{"torso_lift_joint", "head_pan_joint", "head_tilt_joint"};
  for (const std::string side : {"left", "right"}) {
    for (const char* joint : {"shoulder_pan", "shoulder_lift", "upperarm_roll", "elbow_flex",
                              "forearm_roll", "wrist_flex", "wrist_roll", "gripper_l_finger"}) {
      expected.push_back(side + "_" + joint + "_joint");
    }
  }
  EXPECT_EQ(stateJointNames(robot.model), expected);
  ASSERT_EQ(robot.model.mimics().size(), 6u);
  EXPECT_EQ(robot.model.treeJointCount(), 25);
  EXPECT_EQ(robot.model.drive(), DriveType::Differential);
  EXPECT_EQ(robot.model.toolLink(), "left_gripper_tool_frame");
  // Both arms' tips are tools; the pan-tilt head (two joints) is no arm.
  ASSERT_EQ(robot.model.toolCount(), 2);
  EXPECT_EQ(robot.model.tools()[1].link, "right_gripper_tool_frame");
}

TEST(DualArm, TheProfileNamesTheTools) {
  TemporaryFolder folder;
  const std::string profile = folder.write(
      "tools.profile.json", R"({"tools": ["right_gripper_tool_frame", "head_camera_link"]})");
  const Model model = load(testModel("trees/dual_arm.urdf"), profile).model;
  ASSERT_EQ(model.toolCount(), 2);
  EXPECT_EQ(model.toolLink(), "right_gripper_tool_frame");
  EXPECT_EQ(model.tools()[1].link, "head_camera_link");
  EXPECT_EQ(model.toolIndex("left_gripper_tool_frame"), -1);
}

TEST(DualArm, MimicsFollowTheirLeaderThroughMimicsOfMimics) {
  const Model model = dualArm().model;
  const auto mimic = [&](const std::string& name) -> const MimicJoint& {
    for (const MimicJoint& m : model.mimics())
      if (m.joint.name == name) return m;
    throw std::runtime_error("no mimic " + name);
  };
  const std::vector<std::string> names = stateJointNames(model);
  const auto leader = static_cast<int>(
      std::find(names.begin(), names.end(), "left_gripper_l_finger_joint") - names.begin());
  const MimicJoint& mirror = mimic("left_gripper_r_finger_joint");
  EXPECT_EQ(mirror.leader, leader);
  EXPECT_EQ(mirror.multiplier, -1.0);
  // The right tip follows the right finger (−1·q) by −0.5 and 0.02: 0.5 q + 0.02.
  const MimicJoint& tip = mimic("left_gripper_r_finger_tip_joint");
  EXPECT_EQ(tip.leader, leader);
  EXPECT_NEAR(tip.multiplier, 0.5, kTight);
  EXPECT_NEAR(tip.offset, 0.02, kTight);
}

TEST(DualArm, LinkPosesEqualTheReferenceTreeKinematics) {
  const Model model = dualArm().model;
  test::Rng rng(3);
  Workspace ws = makeWorkspace(model);
  for (int trial = 0; trial < 50; ++trial) {
    const State state = test::randomMovingState(model, rng);
    computeBodyPoses(model, state, ws);
    const test::ArmPoses poses = test::armPoses(model, state.q);
    for (int k = 0; k <= model.treeJointCount(); ++k) {
      const Pose& expected = poses.body[static_cast<std::size_t>(k)];
      EXPECT_TRUE(allNear(expected.translation, ws.linkPose[k].translation, 1e-12)) << k;
      EXPECT_TRUE(allNear(expected.rotation, ws.linkPose[k].rotation, 1e-12)) << k;
    }
    EXPECT_TRUE(allNear(poses.tool.translation, ws.toolPose.translation, 1e-12));
  }
}

// At rest τ_i = ∂V/∂q_i, V the reference's potential (a mimic's share reaches its leader by
// the chain rule, as the model's τ_leader += multiplier · τ_mimic), by a 5-point stencil.
std::vector<double> virtualWorkTorques(const Model& model, const State& state) {
  const std::vector<Payload> payloads{state.payload, state.otherPayloads.front()};
  const Vec3 gravity = test::gravityInM(state.slope, state.heading);
  std::vector<double> torques;
  for (int i = 0; i < model.jointCount(); ++i) {
    const auto at = [&](double offset) {
      Eigen::VectorXd q = state.q;
      q[i] += offset;
      return test::potentialEnergy(model, q, payloads, gravity);
    };
    const double h = 1e-3;
    torques.push_back((at(-2 * h) - 8 * at(-h) + 8 * at(h) - at(2 * h)) / (12 * h));
  }
  return torques;
}

// At rest the closed form, with no differencing: tree joint k holds the weight of everything
// outboard of it, τ_k = −z_k · Σ (c_b − o_k) × m_b g (revolute) or −z_k · Σ m_b g
// (prismatic), over the bodies and payloads of its subtree, poses from the reference's
// kinematics; a mimic's share reaches its leader times its multiplier (virtual work).
std::vector<double> staticTorques(const Model& model, const State& state) {
  const int n = model.jointCount();
  const test::ArmPoses poses = test::armPoses(model, state.q);
  const std::vector<test::BodyInM> bodies = test::bodiesInM(model, state);
  const Vec3 gravity = test::gravityInM(state.slope, state.heading);
  const auto outboard = [&](int body, int k) {  // tree joint `body` is k or below it
    for (int b = body; b >= 0; b = model.parent(b))
      if (b == k) return true;
    return false;
  };
  std::vector<double> torques(static_cast<std::size_t>(n), 0.0);
  for (int k = 0; k < model.treeJointCount(); ++k) {
    const bool mimic = k >= n;
    const MimicJoint* follower = mimic ? &model.mimics()[static_cast<std::size_t>(k - n)] : nullptr;
    const ArmJoint& joint = mimic ? follower->joint : model.joints()[static_cast<std::size_t>(k)];
    const Pose& frame = poses.body[static_cast<std::size_t>(k) + 1];
    const Vec3 axis = frame.rotation * joint.axis.normalized();
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
    const auto add = [&](const test::BodyInM& body) {
      force += body.mass * gravity;
      moment += (body.com - frame.translation).cross(body.mass * gravity);
    };
    for (int b = 0; b < model.treeJointCount(); ++b)
      if (outboard(b, k)) add(bodies[static_cast<std::size_t>(b) + 2]);
    for (int t = 0; t < model.toolCount(); ++t) {
      if (outboard(model.tools()[static_cast<std::size_t>(t)].body, k))
        add(bodies[static_cast<std::size_t>(model.treeJointCount() + 2 + t)]);
    }
    const double tau = -(joint.type == JointType::Revolute ? moment : force).dot(axis);
    torques[static_cast<std::size_t>(mimic ? follower->leader : k)] +=
        (mimic ? follower->multiplier : 1.0) * tau;
  }
  return torques;
}

// Both truths at 1e-9 of the load scale. Only positions are differenced (once), so the
// stencil's truncation (h⁴/30 |V⁽⁵⁾|) and rounding (ε |V| / h) fit within it; the 1e-8 of
// test_joint_torques budgets the second differences of the moving checks.
TEST(DualArm, JointTorquesAtRestEqualVirtualWorkAndTheSubtreesWeight) {
  const Model model = dualArm().model;
  test::Rng rng(5);
  Workspace ws = makeWorkspace(model);
  for (int trial = 0; trial < 200; ++trial) {
    State state = test::randomStateAtRestOnASlope(model, rng);
    state.toolWrench.setZero();
    for (Vec6& wrench : state.otherToolWrenches) wrench.setZero();
    const Report& report = evaluate(model, defaultParameters(model), state, ws);
    const std::vector<test::BodyMotion> still(test::bodiesInM(model, state).size());
    const double tolerance = 1e-9 * test::loadScale(model, state, still);
    EXPECT_TRUE(allNear(virtualWorkTorques(model, state), report.jointTorque, tolerance)) << trial;
    EXPECT_TRUE(allNear(staticTorques(model, state), report.jointTorque, tolerance)) << trial;
  }
}

// The payload margin at each tool: that many kg more at that tool (the other's held) brings
// TOM_max to the threshold, the evaluation says.
TEST(DualArm, PayloadMarginsPerToolReachTheThresholds) {
  const LoadedRobot robot = dualArm();
  const Model& model = robot.model;
  test::Rng rng(17);
  Workspace ws = makeWorkspace(model);
  const MarginOptions options;
  MarginWorkspace marginWs = makeMarginWorkspace(model, options);
  int bounded = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const State state = test::randomMovingState(model, rng);
    const Margins& margins = computeMargins(model, robot.parameters, state, options, marginWs);
    ASSERT_EQ(margins.otherPayloadMass.size(), 1u);
    for (int t = 0; t < model.toolCount(); ++t) {
      const MarginSet& set = t == 0 ? margins.payloadMass : margins.otherPayloadMass[0];
      for (int k = 0; k < kMarginThresholdCount; ++k) {
        const Margin& margin = set[static_cast<std::size_t>(k)];
        if (margin.status != MarginStatus::Bounded) continue;
        ++bounded;
        State moved = state;
        payloadAt(moved, t).mass = margin.value;
        const Report& report = evaluate(model, robot.parameters, moved, ws);
        const double scale = report.mass * 9.81;
        EXPECT_NEAR(report.tomMax, margins.thresholds[static_cast<std::size_t>(k)], 1e-9 * scale)
            << "tool " << t << ", threshold " << k << ", trial " << trial;
        EXPECT_EQ(report.tomMaxAxis, margin.axis);
      }
    }
  }
  EXPECT_GT(bounded, 40);
}

// avoidance_joints: Eq. 36 moves the left arm only (every state in the trigger band).
TEST(DualArm, TheAvoidanceMovesOnlyTheProfilesJoints) {
  TemporaryFolder folder;
  std::string joints;
  for (const char* joint : {"shoulder_pan", "shoulder_lift", "upperarm_roll", "elbow_flex",
                            "forearm_roll", "wrist_flex", "wrist_roll"})
    joints += std::string(joints.empty() ? "" : ", ") + "\"left_" + joint + "_joint\"";
  const LoadedRobot robot =
      load(testModel("trees/dual_arm.urdf"),
           folder.write("avoid.json", "{\"avoidance_joints\": [" + joints +
                                          "], \"margins\": {\"tom1\": 1e5, \"tom2\": -1e5}}"));
  const Model& model = robot.model;
  const std::vector<std::string> names = stateJointNames(model);
  AvoidanceWorkspace ws = makeAvoidanceWorkspace(model);
  test::Rng rng(29);
  int moved = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const State state = test::randomStateAtRestOnASlope(model, rng);
    const Suggestion& s = suggestAvoidance(model, robot.parameters, state, ws);
    ASSERT_EQ(s.status, TipOverStatus::Avoiding);
    for (int i = 0; i < model.jointCount(); ++i) {
      const bool listed =
          joints.find("\"" + names[static_cast<std::size_t>(i)] + "\"") != std::string::npos;
      if (!listed) {
        EXPECT_EQ(s.jointRates[i], 0.0) << names[static_cast<std::size_t>(i)];
      }
      if (listed && s.jointRates[i] != 0.0) ++moved;
    }
  }
  EXPECT_GT(moved, 0);
}

// The IK moves the chain to the first tool only: the torso and the left arm.
TEST(DualArm, TheIkMovesTheChainToTheFirstTool) {
  const Model model = dualArm().model;
  PositionIkWorkspace ws(model);
  Eigen::VectorXd start = makeState(model).q;
  for (int i = 0; i < model.jointCount(); ++i) {
    const ArmJoint& joint = model.joints()[static_cast<std::size_t>(i)];
    start[i] = std::clamp(0.4, joint.lowerLimit, joint.upperLimit);
  }
  const Vec3 target = toolPositionInR(model, start, ws) + Vec3(0.02, -0.01, 0.02);
  Eigen::VectorXd q;
  ASSERT_TRUE(solvePositionIk(model, start, target, PositionIkOptions{}, ws, q));
  EXPECT_TRUE(allNear(toolPositionInR(model, q, ws), target, 1e-6));
  std::vector<bool> onPath(static_cast<std::size_t>(model.jointCount()), false);
  for (const int k : model.toolPath())
    if (k < model.jointCount()) onPath[static_cast<std::size_t>(k)] = true;
  for (int i = 0; i < model.jointCount(); ++i) {
    if (!onPath[static_cast<std::size_t>(i)]) {
      EXPECT_EQ(q[i], start[i]) << i;
    }
  }
}

TEST(DualArm, TomEqualsTheIndependentReferenceOnRandomMovingStates) {
  expectTomEqualsTheReference(dualArm().model, 11, 1000);
}

}  // namespace
}  // namespace tipover::loader_test
