// Every bad input fails with one line naming the file and the element, and a kind
// (ErrorKind) that code can test instead of the message.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "loader_test_support.hpp"

namespace tipover::loader_test {
namespace {

using test::allNear;

// --- errors: one line naming the file and the element ---

struct BadInput {
  std::string name;
  ErrorKind kind = ErrorKind::Syntax;
  std::string urdf;                // relative to tests/models
  std::string profile;             // JSON text; empty: none
  std::vector<std::string> parts;  // expected in what()
};

void PrintTo(const BadInput& input, std::ostream* out) { *out << input.name; }

class Errors : public ::testing::TestWithParam<BadInput> {};

TEST_P(Errors, NameTheFileTheElementAndTheKind) {
  const BadInput& input = GetParam();
  TemporaryFolder folder;
  LoadOptions options;
  options.urdfPath = testModel(input.urdf);
  if (!input.profile.empty())
    options.profilePath = folder.write("robot.profile.json", input.profile);
  try {
    (void)loadRobot(options);
    FAIL() << "loaded without an error";
  } catch (const ModelError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    const std::string expectedFile = input.profile.empty() ? options.urdfPath : options.profilePath;
    EXPECT_EQ(e.file(), expectedFile);
    EXPECT_EQ(message.rfind(expectedFile + ": ", 0), 0u) << message;
    for (const std::string& part : input.parts)
      EXPECT_TRUE(contains(message, part)) << message << "\n  lacks: " << part;
    EXPECT_EQ(e.kind(), input.kind) << message << "\n  kind: " << toString(e.kind());
  }
}

const std::string kSmall = "small_wmm/small_wmm.urdf";

INSTANTIATE_TEST_SUITE_P(
    Loader, Errors,
    ::testing::Values(
        BadInput{"MissingUrdf", ErrorKind::Unreadable, "no/such/robot.urdf", "", {"cannot open"}},
        BadInput{"MalformedXml",
                 ErrorKind::Syntax,
                 "bad/malformed.urdf",
                 "",
                 {"line 6", "malformed XML"}},
        BadInput{"UnknownParentLink",
                 ErrorKind::Syntax,
                 "bad/unknown_parent.urdf",
                 "",
                 {"no_such_link", "joint1"}},
        BadInput{"NegativeLinkMass",
                 ErrorKind::OutOfRange,
                 "bad/negative_mass.urdf",
                 "",
                 {"link 'link1'", "negative"}},
        BadInput{"NoWheelsNoProfile",
                 ErrorKind::NoSupportPolygon,
                 "bad/no_wheels.urdf",
                 "",
                 {"wheels:", "no_wheels.profile.json"}},
        BadInput{"UnknownArmJoint",
                 ErrorKind::UnknownName,
                 kSmall,
                 R"({"arm_joints": ["joint1", "foo"]})",
                 {"arm_joints[1]: no joint named 'foo' in small_wmm.urdf"}},
        BadInput{"FixedJointInArm",
                 ErrorKind::UnsupportedJoint,
                 kSmall,
                 R"({"arm_joints": ["joint1", "camera_joint"]})",
                 {"arm_joints[1]", "camera_joint"}},
        BadInput{"MimicCycle",
                 ErrorKind::Structure,
                 "bad/mimic_cycle.urdf",
                 "",
                 {"joint 'arm_joint_2'", "<mimic> joints form a cycle through 'arm_joint_2'"}},
        BadInput{"MimicOfAnUnknownJoint",
                 ErrorKind::Structure,
                 "bad/mimic_unknown.urdf",
                 "",
                 {"joint 'arm_joint_3'", "<mimic> follows 'elbow_joint', which is no joint"}},
        BadInput{"MimicInArmJoints",
                 ErrorKind::Structure,
                 "trees/dual_arm.urdf",
                 R"({"arm_joints": ["torso_lift_joint", "left_gripper_r_finger_joint"]})",
                 {"arm_joints[1]", "is a mimic of 'left_gripper_l_finger_joint'"}},
        BadInput{"ArmJointListedTwice",
                 ErrorKind::UnknownKey,
                 kSmall,
                 R"({"arm_joints": ["joint2", "joint1", "joint2"]})",
                 {"arm_joints[2]", "'joint2' is listed twice"}},
        BadInput{
            "FloatingJointInArm",
            ErrorKind::UnsupportedJoint,
            "inertia_warnings/inertia_warnings.urdf",
            R"({"arm_joints": ["tag_joint"], "support_polygon": [[0.2, 0, 0], [-0.1, 0.2, 0], [-0.1, -0.2, 0]]})",
            {"arm_joints[0]", "tag_joint", "not revolute, continuous or prismatic"}},
        BadInput{"UnknownKey",
                 ErrorKind::UnknownKey,
                 kSmall,
                 R"({"platfrom_link": "base_link"})",
                 {"platfrom_link: unknown key"}},
        BadInput{"UnknownNestedKey",
                 ErrorKind::UnknownKey,
                 kSmall,
                 R"({"payload": {"mass": 1, "centre": [0, 0, 0]}})",
                 {"payload.centre: unknown key"}},
        BadInput{"HugeProfileNumber",
                 ErrorKind::OutOfRange,
                 kSmall,
                 R"({"payload": {"mass": 1e30, "com": [0, 0, 0]}})",
                 {"payload.mass: 1e+30 is above the limit 1e+06"}},
        BadInput{"ProfileNulByte",
                 ErrorKind::Syntax,
                 kSmall,
                 std::string("{}\0{}", 5),
                 {"byte 2: a NUL byte"}},
        BadInput{"WrongType",
                 ErrorKind::WrongType,
                 kSmall,
                 R"({"platform_link": 3})",
                 {"platform_link: expected a string, found number"}},
        BadInput{"UnknownLink",
                 ErrorKind::UnknownName,
                 kSmall,
                 R"({"tool_link": "hand"})",
                 {"tool_link: no link named 'hand'"}},
        BadInput{"ToolOnNoArmJoint",
                 ErrorKind::Structure,
                 kSmall,
                 R"({"tool_link": "arm_base_link"})",
                 {"tool_link", "'arm_base_link' moves with no arm joint"}},
        BadInput{"UnknownToolInTools",
                 ErrorKind::UnknownName,
                 kSmall,
                 R"({"tools": ["link2", "hand"]})",
                 {"tools[1]: no link named 'hand'"}},
        BadInput{"ToolsOnNoArmJoint",
                 ErrorKind::Structure,
                 kSmall,
                 R"({"tools": ["arm_base_link"]})",
                 {"tools[0]", "'arm_base_link' moves with no arm joint"}},
        BadInput{"ToolsAndToolLink",
                 ErrorKind::WrongType,
                 kSmall,
                 R"({"tool_link": "link2", "tools": ["link2"]})",
                 {"tools: give either tool_link or tools"}},
        BadInput{"PayloadComLength",
                 ErrorKind::WrongType,
                 kSmall,
                 R"({"payload": {"mass": 1, "com": [0, 0]}})",
                 {"payload.com: expected 3 numbers, found 2"}},
        BadInput{"NegativePayload",
                 ErrorKind::OutOfRange,
                 kSmall,
                 R"({"payload": {"mass": -1}})",
                 {"payload.mass: must not be negative"}},
        BadInput{"HugeNumber",
                 ErrorKind::Syntax,
                 kSmall,
                 R"({"payload": {"mass": 1e999}})",
                 {"payload.mass", "overflow"}},
        BadInput{"HugeNumberInArray",
                 ErrorKind::Syntax,
                 kSmall,
                 R"({"payload": {"com": [0, -1e999, 0]}})",
                 {"payload.com[1]", "overflow"}},
        BadInput{"SyntaxError",
                 ErrorKind::Syntax,
                 kSmall,
                 "{\"margins\": {\"tom1\": -5,}}",
                 {"margins", "parse error at line 1"}},
        BadInput{"MarginsOrder",
                 ErrorKind::OutOfRange,
                 kSmall,
                 R"({"margins": {"tom1": -600, "tom2": -10}})",
                 {"margins.tom2: -10 must be below margins.tom1 (-600)"}},
        BadInput{
            "ContactNamesLength",
            ErrorKind::WrongType,
            kSmall,
            R"({"support_polygon": [[0.3, 0, -0.15], [-0.2, 0.25, -0.15], [-0.2, -0.25, -0.15]],
                     "contact_names": ["a", "b"]})",
            {"contact_names: has 2 names for 3 contacts"}},
        BadInput{"ContactNamesWithoutContacts",
                 ErrorKind::Structure,
                 kSmall,
                 R"({"contact_names": ["a", "b", "c"]})",
                 {"contact_names: names the contacts"}},
        BadInput{"GainsLength",
                 ErrorKind::WrongType,
                 kSmall,
                 R"({"joint_gains": [0.001, 0.001]})",
                 {"joint_gains: 2 values for 3 arm joints"}},
        BadInput{"NegativeJerkLimit",
                 ErrorKind::OutOfRange,
                 kSmall,
                 R"({"platform_jerk_limits": [5, -1, 10]})",
                 {"platform_jerk_limits[1]: must be positive"}},
        BadInput{"AccelerationLimitsLength",
                 ErrorKind::WrongType,
                 kSmall,
                 R"({"platform_acceleration_limits": [1, 1]})",
                 {"platform_acceleration_limits: expected 3 numbers, found 2"}},
        BadInput{"ZeroJointAccelerationLimit",
                 ErrorKind::OutOfRange,
                 kSmall,
                 R"({"joint_acceleration_limit": 0})",
                 {"joint_acceleration_limit: must be positive"}},
        BadInput{"ZeroRateLimit",
                 ErrorKind::OutOfRange,
                 kSmall,
                 R"({"joint_rate_limits": 0})",
                 {"joint_rate_limits: must be positive"}},
        BadInput{"LimitsLength",
                 ErrorKind::WrongType,
                 kSmall,
                 R"({"joint_limits": [[-1, 1]]})",
                 {"joint_limits: 1 entries for 3 arm joints"}},
        BadInput{"TwoWheels",
                 ErrorKind::NoSupportPolygon,
                 kSmall,
                 R"({"wheels": {"links": ["front_left_wheel", "rear_left_wheel"]}})",
                 {"wheels.links"}},
        BadInput{"WheelWithoutRadius",
                 ErrorKind::Structure,
                 kSmall,
                 R"({"wheels": {"links": ["battery", "front_left_wheel", "rear_left_wheel"]}})",
                 {"wheels.links[0]", "battery", "wheels.radius"}},
        BadInput{"TooFewPolygonPoints",
                 ErrorKind::NoSupportPolygon,
                 kSmall,
                 R"({"support_polygon": [[0, 0, 0], [1, 0, 0]]})",
                 {"support_polygon: needs at least 3"}},
        BadInput{
            "NonConvexPolygon",
            ErrorKind::NoSupportPolygon,
            kSmall,
            R"({"support_polygon": [[-0.3, -0.3, 0], [0, -0.1, 0], [0.3, -0.3, 0], [0, 0.3, 0]]})",
            {"support_polygon: ", "not strictly convex"}},
        BadInput{
            "ClockwisePolygon",
            ErrorKind::NoSupportPolygon,
            kSmall,
            R"({"support_polygon": [[0.3, 0.3, 0], [0.3, -0.3, 0], [-0.3, -0.3, 0], [-0.3, 0.3, 0]]})",
            {"support_polygon: ", "counterclockwise"}},
        BadInput{"PlatformOnTheArm",
                 ErrorKind::Structure,
                 kSmall,
                 R"({"platform_link": "link2"})",
                 {"platform_link", "joint2"}}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return info.param.name; });

// The lists of state joints (ik_joints, avoidance_joints) on the dual-arm tree robot: a name
// that is no joint, a wheel, a caster's swivel, a mimic, twice, an empty list.
const std::string kDualArm = "trees/dual_arm.urdf";

INSTANTIATE_TEST_SUITE_P(
    JointLists, Errors,
    ::testing::Values(
        BadInput{"UnknownIkJoint",
                 ErrorKind::UnknownName,
                 kDualArm,
                 R"({"ik_joints": ["left_elbow_flex_joint", "elbow"]})",
                 {"ik_joints[1]: no joint named 'elbow' in dual_arm.urdf"}},
        BadInput{"WheelInIkJoints",
                 ErrorKind::Structure,
                 kDualArm,
                 R"({"ik_joints": ["left_elbow_flex_joint", "left_wheel_joint"]})",
                 {"ik_joints[1]: joint 'left_wheel_joint' is a wheel, no state joint"}},
        BadInput{"CasterSwivelInIkJoints",
                 ErrorKind::Structure,
                 kDualArm,
                 R"({"ik_joints": ["front_caster_swivel"]})",
                 {"ik_joints[0]: joint 'front_caster_swivel' is no state joint"}},
        BadInput{"MimicInIkJoints",
                 ErrorKind::Structure,
                 kDualArm,
                 R"({"ik_joints": ["left_gripper_r_finger_joint"]})",
                 {"ik_joints[0]: joint 'left_gripper_r_finger_joint' is a mimic joint: it "
                  "follows its leader"}},
        BadInput{"IkJointListedTwice",
                 ErrorKind::UnknownKey,
                 kDualArm,
                 R"({"ik_joints": ["left_elbow_flex_joint", "torso_lift_joint",
                                   "left_elbow_flex_joint"]})",
                 {"ik_joints[2]: 'left_elbow_flex_joint' is listed twice"}},
        BadInput{"EmptyIkJoints",
                 ErrorKind::WrongType,
                 kDualArm,
                 R"({"ik_joints": []})",
                 {"ik_joints: lists no joint"}},
        BadInput{"IkJointsNoArray",
                 ErrorKind::WrongType,
                 kDualArm,
                 R"({"ik_joints": "left_elbow_flex_joint"})",
                 {"ik_joints: expected an array"}},
        BadInput{"WheelInAvoidanceJoints",
                 ErrorKind::Structure,
                 kDualArm,
                 R"({"avoidance_joints": ["right_wheel_joint"]})",
                 {"avoidance_joints[0]: joint 'right_wheel_joint' is a wheel, no state joint"}},
        BadInput{"EmptyAvoidanceJoints",
                 ErrorKind::WrongType,
                 kDualArm,
                 R"({"avoidance_joints": []})",
                 {"avoidance_joints: lists no joint"}}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return info.param.name; });

TEST(Errors, MissingProfileNamesTheProfile) {
  LoadOptions options;
  options.urdfPath = smallWmm();
  options.profilePath = testModel("small_wmm/absent.profile.json");
  try {
    (void)loadRobot(options);
    FAIL() << "loaded without an error";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.file(), options.profilePath);
    EXPECT_TRUE(contains(e.what(), "cannot open")) << e.what();
  }
}

}  // namespace
}  // namespace tipover::loader_test
