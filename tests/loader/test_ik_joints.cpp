// The profile's ik_joints (issue 8) on the dual-arm tree robot of tests/models, with the IK
// given the left arm's seven joints: every IK moves those joints only (the others keep their
// positions bit for bit) — the position IK of a tool target, the sweep's tool maps, the
// simulator's tool path and the 3D drag — and the tool still reaches its target by the
// independent forward kinematics of tests/support/reference.
#include "loader_test_support.hpp"
#include "support/reference.hpp"
#include "tipover/app/drag.hpp"
#include "tipover/app/map_request.hpp"
#include "tipover/core/position_ik.hpp"
#include "tipover/core/simulate.hpp"
#include "tipover/core/sweep.hpp"

namespace tipover::loader_test {
namespace {

using test::allNear;

// The left arm's joints, as the profile lists them.
std::vector<std::string> leftArm() {
  std::vector<std::string> names;
  for (const char* joint : {"shoulder_pan", "shoulder_lift", "upperarm_roll", "elbow_flex",
                            "forearm_roll", "wrist_flex", "wrist_roll"})
    names.push_back(std::string("left_") + joint + "_joint");
  return names;
}

LoadedRobot withLeftArmIk(TemporaryFolder& folder) {
  std::string list;
  for (const std::string& name : leftArm()) list += (list.empty() ? "\"" : ", \"") + name + "\"";
  return load(testModel("trees/dual_arm.urdf"),
              folder.write("ik.json", "{\"ik_joints\": [" + list + "]}"));
}

bool inLeftArm(const Model& model, int joint) {
  const std::vector<std::string> names = leftArm();
  const std::string& name = model.joints()[static_cast<std::size_t>(joint)].name;
  return std::find(names.begin(), names.end(), name) != names.end();
}

int jointNamed(const Model& model, const std::string& name) {
  for (int i = 0; i < model.jointCount(); ++i)
    if (model.joints()[static_cast<std::size_t>(i)].name == name) return i;
  throw std::invalid_argument("no joint " + name);
}

// At rest with every joint at 0.4 (within its limits): both arms bent, away from a singular
// stretch.
State bent(const Model& model) {
  State state = makeState(model);
  for (int i = 0; i < model.jointCount(); ++i) {
    const ArmJoint& joint = model.joints()[static_cast<std::size_t>(i)];
    state.q[i] = std::clamp(0.4, joint.lowerLimit, joint.upperLimit);
  }
  return state;
}

// The first tool's origin in frame R by the reference's forward kinematics.
Vec3 referenceTool(const Model& model, const Eigen::VectorXd& q) {
  return test::armPoses(model, q).tool.translation - model.originR();
}

// The joints off the left arm keep `start`'s positions exactly; some of the arm's moved.
void expectOnlyTheLeftArmMoved(const Model& model, const Eigen::VectorXd& start,
                               const Eigen::VectorXd& q) {
  int moved = 0;
  for (int i = 0; i < model.jointCount(); ++i) {
    if (!inLeftArm(model, i)) {
      EXPECT_EQ(q[i], start[i]) << model.joints()[static_cast<std::size_t>(i)].name;
    } else if (q[i] != start[i]) {
      ++moved;
    }
  }
  EXPECT_GT(moved, 0);
}

TEST(IkJoints, TheProfileGivesTheIkOneFlagPerStateJoint) {
  TemporaryFolder folder;
  const LoadedRobot robot = withLeftArmIk(folder);
  const Model& model = robot.model;
  ASSERT_EQ(robot.parameters.ikJoints.size(), static_cast<std::size_t>(model.jointCount()));
  for (int i = 0; i < model.jointCount(); ++i)
    EXPECT_EQ(robot.parameters.ikJoints[static_cast<std::size_t>(i)], inLeftArm(model, i)) << i;
  std::vector<int> expected;
  for (const std::string& name : leftArm()) expected.push_back(jointNamed(model, name));
  EXPECT_EQ(toolIkJoints(model, robot.parameters.ikJoints), expected);
  // Without the key: the chain to the first tool, the torso included.
  const LoadedRobot plain = load(testModel("trees/dual_arm.urdf"));
  EXPECT_TRUE(plain.parameters.ikJoints.empty());
  expected.insert(expected.begin(), jointNamed(model, "torso_lift_joint"));
  EXPECT_EQ(toolIkJoints(plain.model, plain.parameters.ikJoints), expected);
}

TEST(IkJoints, AToolTargetMovesOnlyTheListedJointsAndTheToolReachesIt) {
  TemporaryFolder folder;
  const LoadedRobot robot = withLeftArmIk(folder);
  const Model& model = robot.model;
  PositionIkWorkspace ws(model);
  const Eigen::VectorXd start = bent(model).q;
  PositionIkOptions options;
  options.ikJoints = robot.parameters.ikJoints;
  for (const Vec3& offset : {Vec3(0.03, -0.02, 0.02), Vec3(-0.05, 0.04, -0.03)}) {
    const Vec3 target = referenceTool(model, start) + offset;
    Eigen::VectorXd q;
    ASSERT_TRUE(solvePositionIk(model, start, target, options, ws, q)) << offset.transpose();
    EXPECT_TRUE(allNear(referenceTool(model, q), target, 2e-6));
    expectOnlyTheLeftArmMoved(model, start, q);
    // The same target without ik_joints moves the torso too: the mask made the difference.
    ASSERT_TRUE(solvePositionIk(model, start, target, PositionIkOptions{}, ws, q));
    EXPECT_NE(q[jointNamed(model, "torso_lift_joint")],
              start[jointNamed(model, "torso_lift_joint")]);
  }
}

TEST(IkJoints, TheToolMapsCellsMoveOnlyTheListedJoints) {
  TemporaryFolder folder;
  const LoadedRobot robot = withLeftArmIk(folder);
  const Model& model = robot.model;
  const State base = bent(model);
  const Vec3 tool = referenceTool(model, base.q);
  const std::vector<MapAxisRequest> axes = {{"tool_x", "", tool.x() - 0.04, tool.x() + 0.04, 3},
                                            {"tool_y", "", tool.y() - 0.04, tool.y() + 0.04, 3}};
  const MapSpec spec = mapSpecFor(model, robot.parameters, "dual_arm", axes, base, "test");
  const long cells = cellCount(spec.sweep);
  SweepResult result = makeSweepResult(model.jointCount(), false, 0, cells);
  ASSERT_TRUE(runSweep(model, robot.parameters, spec.sweep, 1, result));
  int reached = 0;
  for (long c = 0; c < cells; ++c) {
    if (!result.reached[static_cast<std::size_t>(c)]) continue;  // past a joint limit
    ++reached;
    const Eigen::VectorXd q = result.q.col(c);
    const Vec3 target(spec.sweep.axes[0].values[static_cast<std::size_t>(c % 3)],
                      spec.sweep.axes[1].values[static_cast<std::size_t>(c / 3)], tool.z());
    EXPECT_TRUE(allNear(referenceTool(model, q), target, 2e-6)) << c;
    expectOnlyTheLeftArmMoved(model, base.q, q);
  }
  EXPECT_GE(reached, 7);
}

TEST(IkJoints, TheSimulatorsToolPathMovesOnlyTheListedJoints) {
  TemporaryFolder folder;
  const LoadedRobot robot = withLeftArmIk(folder);
  const Model& model = robot.model;
  Scenario scenario;
  scenario.initial = bent(model);
  scenario.arm.kind = ArmTaskKind::ToolPath;
  scenario.arm.toolPath.amplitude = Vec3(0.03, 0.02, 0.02);
  scenario.arm.toolPath.angularFrequency = Vec3(3.0, 2.0, 2.5);
  scenario.duration = 0.5;
  scenario.parameters = robot.parameters;
  scenario.parameters.scheme = AvoidanceScheme::None;
  const Simulation run = simulate(model, scenario);
  const SimulationHistory& h = run.history;
  double worst = 0.0;
  for (int k = 0; k < h.samples(); ++k) {
    for (int i = 0; i < model.jointCount(); ++i) {
      if (!inLeftArm(model, i)) {
        ASSERT_EQ(h.q(i, k), scenario.initial.q[i]) << i << " at " << k;
      }
    }
    worst = std::max(worst, (referenceTool(model, h.q.col(k)) - h.toolTarget.col(k)).norm());
  }
  expectOnlyTheLeftArmMoved(model, scenario.initial.q, h.q.col(h.samples() - 1));
  EXPECT_LT(worst, 1e-3);  // the arm alone follows the path: within a millimetre throughout
}

TEST(IkJoints, ADragMovesOnlyTheListedJoints) {
  TemporaryFolder folder;
  const LoadedRobot robot = withLeftArmIk(folder);
  const Model& model = robot.model;
  const State state = bent(model);
  DragWorkspace ws(model);
  const Vec3 grabbed(0.05, 0.0, 0.0);
  const int leftWrist = jointNamed(model, "left_wrist_flex_joint") + 1;  // its workspace body
  const Vec3 start = dragPoint(model, state, leftWrist, grabbed, ws);
  const Vec3 target = start + Vec3(0.02, 0.01, -0.02);
  const Eigen::VectorXd dq =
      dragStep(model, state, leftWrist, grabbed, target, 0.05, robot.parameters.ikJoints, ws);
  State moved = state;
  moved.q += dq;
  expectOnlyTheLeftArmMoved(model, state.q, moved.q);
  EXPECT_LT((dragPoint(model, moved, leftWrist, grabbed, ws) - target).norm(),
            (start - target).norm());
  // A link of the right arm, whose joints the IK may not move, stays where it is.
  const int rightWrist = jointNamed(model, "right_wrist_flex_joint") + 1;
  const Eigen::VectorXd none =
      dragStep(model, state, rightWrist, grabbed, target, 0.05, robot.parameters.ikJoints, ws);
  EXPECT_TRUE(none.isZero(0.0)) << none.transpose();
}

}  // namespace
}  // namespace tipover::loader_test
