// tipover_io: state files in (units, defaults, one clear message per mistake), model and
// report JSON out (every key, in the units and frames the spec gives), URDF roll-pitch-yaw.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <set>
#include <string>

#include "support/scratch_folder.hpp"
#include "tipover/io/json_io.hpp"
#include "tipover/io/session_json.hpp"

namespace tipover {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr const char* kFile = "s.json";

// A two-joint arm (revolute within ±90°, prismatic within [-0.1, 0.5] m) on a square
// platform; every rotation is the identity, so positions add up by hand.
Model twoJointModel(bool secondTool = false) {
  ModelDescription model;
  model.name = "two-joint";
  model.platformLink = "base";
  model.armRootLink = "arm_base";
  model.toolLink = "tool";
  model.originR = Vec3(0.1, 0.0, 0.4);
  model.platform = {40.0, Vec3(0.0, 0.0, 0.2), Mat3::Identity()};
  model.armRoot = {3.0, Vec3(0.0, 0.0, 0.05), 0.01 * Mat3::Identity()};

  ArmJoint shoulder;
  shoulder.name = "shoulder";
  shoulder.type = JointType::Revolute;
  shoulder.parentToJoint.translation = Vec3(0.0, 0.0, 0.1);
  shoulder.lowerLimit = -kPi / 2;
  shoulder.upperLimit = kPi / 2;
  shoulder.velocityLimit = 2.0;
  shoulder.effortLimit = 50.0;
  ArmJoint slide;
  slide.name = "slide";
  slide.type = JointType::Prismatic;
  slide.parentToJoint.translation = Vec3(0.3, 0.0, 0.0);
  slide.axis = Vec3::UnitX();
  slide.lowerLimit = -0.1;
  slide.upperLimit = 0.5;
  slide.velocityLimit = 0.5;  // effort left unbounded
  model.joints = {shoulder, slide};
  model.armBodies = {{2.0, Vec3(0.15, 0.0, 0.0), 0.02 * Mat3::Identity()},
                     {1.0, Vec3(0.05, 0.0, 0.0), 0.01 * Mat3::Identity()}};
  model.toolInBody.translation = Vec3(0.1, 0.0, 0.0);

  model.polygon = {Vec2(-0.3, -0.25), Vec2(0.3, -0.25), Vec2(0.3, 0.25), Vec2(-0.3, 0.25)};
  for (const Vec2& vertex : model.polygon)
    model.wheels.push_back({"wheel", 0.1, Vec3(vertex.x(), vertex.y(), 0.0)});
  model.defaultPayload = {2.0, Vec3(0.0, 0.0, 0.1)};
  if (secondTool)
    model.otherTools.push_back({"gripper", 0, Pose{Mat3::Identity(), Vec3(0, 0.2, 0)}});
  return Model(std::move(model));
}

State parse(const std::string& text) { return parseStateJson(twoJointModel(), text, kFile); }

// The message of the InputError that parsing `text` throws; empty when none is thrown.
std::string errorOf(const std::string& text) {
  try {
    (void)parse(text);
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), kFile);
    return error.what();
  }
  return {};
}

TEST(StateJson, ReadsEveryKeyInSiUnits) {
  const State state = parse(R"({
    "q": [0.5, 0.2], "qd": [-1.0, 0.1], "qdd": [2.0, -0.3],
    "platform": {"velocity": [0.3, 0.1, 0.4], "acceleration": [0.2, -0.1, 0.5]},
    "slope_deg": 10, "heading_deg": -90,
    "payload": {"mass": 1.5, "com": [0.01, 0.02, 0.03]},
    "tool_wrench": [1, 2, 3, 4, 5, 6]
  })");
  EXPECT_EQ(state.q, Eigen::Vector2d(0.5, 0.2));
  EXPECT_EQ(state.qd, Eigen::Vector2d(-1.0, 0.1));
  EXPECT_EQ(state.qdd, Eigen::Vector2d(2.0, -0.3));
  EXPECT_EQ(state.platform.velocity, Vec3(0.3, 0.1, 0.4));
  EXPECT_EQ(state.platform.acceleration, Vec3(0.2, -0.1, 0.5));
  EXPECT_DOUBLE_EQ(state.slope, kPi / 18);
  EXPECT_DOUBLE_EQ(state.heading, -kPi / 2);
  EXPECT_EQ(state.payload.mass, 1.5);
  EXPECT_EQ(state.payload.com, Vec3(0.01, 0.02, 0.03));
  Vec6 wrench;
  wrench << 1, 2, 3, 4, 5, 6;
  EXPECT_EQ(state.toolWrench, wrench);
}

TEST(StateJson, KeysLeftOutAreZeroExceptThePayload) {
  const Model model = twoJointModel();
  const State state = parseStateJson(model, "{}", kFile);
  EXPECT_EQ(state.q, Eigen::Vector2d::Zero());
  EXPECT_EQ(state.qd, Eigen::Vector2d::Zero());
  EXPECT_EQ(state.qdd, Eigen::Vector2d::Zero());
  EXPECT_EQ(state.platform.velocity, Vec3::Zero());
  EXPECT_EQ(state.platform.acceleration, Vec3::Zero());
  EXPECT_EQ(state.slope, 0.0);
  EXPECT_EQ(state.heading, 0.0);
  EXPECT_EQ(state.toolWrench, Vec6::Zero());
  EXPECT_EQ(state.payload.mass, model.defaultPayload().mass);
  EXPECT_EQ(state.payload.com, model.defaultPayload().com);
}

TEST(StateJson, JointsMayBeGivenByName) {
  const State state = parse(R"({"q": {"slide": 0.25}, "qd": {"shoulder": -1, "slide": 0.1}})");
  EXPECT_EQ(state.q[0], 0.0);
  EXPECT_EQ(state.q[1], 0.25);
  EXPECT_EQ(state.qd[0], -1.0);
  EXPECT_EQ(state.qd[1], 0.1);
  EXPECT_EQ(state.qdd.norm(), 0.0);
  EXPECT_EQ(errorOf(R"({"q": {"elbow": 1}})"),
            std::string(kFile) + ": q.elbow: no state joint of that name");
  EXPECT_NE(errorOf(R"({"q": {"slide": "far"}})").find("q.slide"), std::string::npos);
}

TEST(StateJson, APayloadKeyLeftOutTakesTheDefault) {
  const Model model = twoJointModel();
  const State heavier = parseStateJson(model, R"({"payload": {"mass": 3}})", kFile);
  EXPECT_EQ(heavier.payload.mass, 3.0);
  EXPECT_EQ(heavier.payload.com, model.defaultPayload().com);
  const State moved = parseStateJson(model, R"({"payload": {"com": [1, 2, 3]}})", kFile);
  EXPECT_EQ(moved.payload.mass, model.defaultPayload().mass);
  EXPECT_EQ(moved.payload.com, Vec3(1, 2, 3));
}

// Two tools ("tool" on the slide, "gripper" on the shoulder's body): payloads and tool
// wrenches keyed by tool link or listed in tool order; the first tool's single-tool form
// reads the same as its keyed form.
TEST(StateJson, ReadsAPayloadAndAWrenchPerTool) {
  const Model model = twoJointModel(true);
  ASSERT_EQ(model.toolCount(), 2);
  const State keyed = parseStateJson(model, R"({
    "payloads": {"gripper": {"mass": 1.5, "com": [0, 0, 0.02]}, "tool": {"mass": 3}},
    "tool_wrenches": {"gripper": [0, 0, -20, 0, 0, 1]}})",
                                     kFile);
  EXPECT_EQ(keyed.payload.mass, 3.0);
  EXPECT_EQ(keyed.payload.com, model.defaultPayload().com);
  ASSERT_EQ(keyed.otherPayloads.size(), 1u);
  EXPECT_EQ(keyed.otherPayloads[0].mass, 1.5);
  EXPECT_EQ(keyed.otherPayloads[0].com, Vec3(0, 0, 0.02));
  EXPECT_EQ(keyed.toolWrench, Vec6::Zero());
  EXPECT_EQ(keyed.otherToolWrenches[0], (Vec6() << 0, 0, -20, 0, 0, 1).finished());

  const State listed = parseStateJson(model, R"({
    "payloads": [{"mass": 3}, {"mass": 1.5, "com": [0, 0, 0.02]}],
    "tool_wrenches": [[0, 0, 0, 0, 0, 0], [0, 0, -20, 0, 0, 1]]})",
                                      kFile);
  EXPECT_EQ(listed.payload.mass, keyed.payload.mass);
  EXPECT_EQ(listed.otherPayloads[0].com, keyed.otherPayloads[0].com);
  EXPECT_EQ(listed.otherToolWrenches[0], keyed.otherToolWrenches[0]);

  const State single = parseStateJson(model, R"({"payload": {"mass": 3, "com": [0.1, 0, 0]},
    "tool_wrench": [1, 2, 3, 4, 5, 6]})",
                                      kFile);
  const State firstKeyed = parseStateJson(model, R"({
    "payloads": {"tool": {"mass": 3, "com": [0.1, 0, 0]}},
    "tool_wrenches": {"tool": [1, 2, 3, 4, 5, 6]}})",
                                          kFile);
  EXPECT_EQ(single.payload.mass, firstKeyed.payload.mass);
  EXPECT_EQ(single.payload.com, firstKeyed.payload.com);
  EXPECT_EQ(single.toolWrench, firstKeyed.toolWrench);
  EXPECT_EQ(single.otherPayloads[0].mass, firstKeyed.otherPayloads[0].mass);

  // Written back as lists in tool order, read back the same.
  const State back = parseStateJson(model, stateJson(keyed), kFile);
  EXPECT_EQ(back.otherPayloads[0].com, keyed.otherPayloads[0].com);
  EXPECT_EQ(back.otherToolWrenches[0], keyed.otherToolWrenches[0]);
}

TEST(StateJson, NamesAToolKeyThatIsNoTool) {
  const Model model = twoJointModel(true);
  const auto errorWith = [&](const std::string& text) {
    try {
      (void)parseStateJson(model, text, kFile);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_EQ(errorWith(R"({"payloads": {"slide": {"mass": 1}}})"),
            "s.json: payloads.slide: no tool of that name (tools: tool, gripper)");
  EXPECT_EQ(errorWith(R"({"tool_wrenches": {"hand": [0, 0, 0, 0, 0, 0]}})"),
            "s.json: tool_wrenches.hand: no tool of that name (tools: tool, gripper)");
  EXPECT_EQ(errorWith(R"({"payloads": [{"mass": 1}]})"),
            "s.json: payloads: has 1 entries, one per tool (tool, gripper) expected");
  EXPECT_EQ(errorWith(R"({"payload": {"mass": 1}, "payloads": {"tool": {"mass": 1}}})"),
            "s.json: payloads: give either payload or payloads");
  EXPECT_EQ(errorWith(R"({"payloads": {"gripper": {"mass": -1}}})"),
            "s.json: payloads.gripper.mass: is negative");
}

TEST(StateJson, NamesTheElementThatIsNotANumber) {
  EXPECT_EQ(errorOf(R"({"q": [0, "abc"]})"), R"(s.json: q[1]: expected a number, got "abc")");
  EXPECT_EQ(errorOf(R"({"platform": {"velocity": [0, 0, null]}})"),
            "s.json: platform.velocity[2]: expected a number, got null");
  EXPECT_EQ(errorOf(R"({"slope_deg": true})"), "s.json: slope_deg: expected a number, got true");
  EXPECT_EQ(errorOf(R"({"payload": {"com": [0, [1], 0]}})"),
            "s.json: payload.com[1]: expected a number, got an array");
}

TEST(StateJson, RejectsArraysOfTheWrongLengthOrType) {
  EXPECT_EQ(errorOf(R"({"q": [0]})"), "s.json: q: expected 2 numbers (one per arm joint), got 1");
  EXPECT_EQ(errorOf(R"({"qdd": 1})"),
            "s.json: qdd: expected an array of 2 numbers (one per arm joint), got 1");
  EXPECT_EQ(errorOf(R"({"tool_wrench": [1, 2, 3]})"),
            "s.json: tool_wrench: expected 6 numbers, got 3");
  EXPECT_EQ(errorOf(R"({"platform": {"acceleration": [1, 2, 3, 4]}})"),
            "s.json: platform.acceleration: expected 3 numbers, got 4");
}

TEST(StateJson, RejectsAnythingButObjectsWhereObjectsBelong) {
  EXPECT_EQ(errorOf("[1, 2]"), "s.json: expected a JSON object, got an array");
  EXPECT_EQ(errorOf(R"({"platform": 3})"), "s.json: platform: expected an object, got 3");
  EXPECT_EQ(errorOf(R"({"payload": "heavy"})"),
            R"(s.json: payload: expected an object, got "heavy")");
}

TEST(StateJson, RejectsUnknownKeysAtEveryLevel) {
  EXPECT_EQ(errorOf(R"({"slope": 5})"),
            "s.json: slope: unknown key (expected one of: q, qd, qdd, platform, slope_deg, "
            "heading_deg, payload, tool_wrench, payloads, tool_wrenches)");
  EXPECT_EQ(errorOf(R"({"platform": {"speed": [0, 0, 0]}})"),
            "s.json: platform.speed: unknown key (expected one of: velocity, acceleration)");
  EXPECT_EQ(errorOf(R"({"payload": {"mass": 1, "cog": [0, 0, 0]}})"),
            "s.json: payload.cog: unknown key (expected one of: mass, com)");
}

TEST(StateJson, RejectsAKeyGivenTwice) {
  EXPECT_EQ(errorOf(R"({"q": [0, 0], "q": [0.1, 0]})"), "s.json: q: given twice");
  EXPECT_EQ(errorOf(R"({"payload": {"mass": 1, "mass": 2}})"), "s.json: payload.mass: given twice");
}

TEST(StateJson, ReportsMalformedJsonWithLineAndColumn) {
  // The input ends after " 0" on line 2: nlohmann fails reading column 3.
  const std::string truncated = errorOf("{\"q\": [0,\n 0");
  EXPECT_EQ(truncated.rfind("s.json: line 2, column 3: invalid JSON: ", 0), 0u) << truncated;
  EXPECT_NE(truncated.find("unexpected end of input"), std::string::npos) << truncated;
  const std::string trailingComma = errorOf("{\"q\": [0, 0],}");
  EXPECT_EQ(trailingComma.rfind("s.json: line 1, column 14: invalid JSON: ", 0), 0u)
      << trailingComma;
}

TEST(StateJson, ExplainsThatJsonHasNoNanOrInfinity) {
  EXPECT_EQ(errorOf(R"({"q": [NaN, 0]})"),
            "s.json: line 1, column 8: NaN is not a JSON number (JSON has no NaN or Infinity); "
            "give a finite number");
  EXPECT_EQ(errorOf("{\n\"qd\": [0, -Infinity]}"),
            "s.json: line 2, column 12: Infinity is not a JSON number (JSON has no NaN or "
            "Infinity); give a finite number");
  EXPECT_EQ(errorOf("{\"q\": [0,\n  1e999]}"),
            "s.json: line 2, column 3: 1e999 is not a finite number (too large for a double)");
}

TEST(StateJson, NamesTheJointPastItsLimitInDegrees) {
  const std::string message = errorOf(R"({"q": [2.0, 0]})");
  EXPECT_EQ(message.rfind("s.json: q[0] (shoulder): ", 0), 0u) << message;
  EXPECT_NE(message.find("upper limit"), std::string::npos) << message;
  EXPECT_NE(message.find("90°"), std::string::npos) << message;
  const std::string slide = errorOf(R"({"q": [0, -0.2]})");
  EXPECT_EQ(slide.rfind("s.json: q[1] (slide): ", 0), 0u) << slide;
  EXPECT_NE(slide.find("lower limit"), std::string::npos) << slide;
}

TEST(StateJson, RejectsANegativeMass) {
  const std::string message = errorOf(R"({"payload": {"mass": -1}})");
  EXPECT_EQ(message.rfind("s.json: payload.mass: ", 0), 0u) << message;
  EXPECT_NE(message.find("negative"), std::string::npos) << message;
}

TEST(StateJson, ReadsAFileAndNamesOneThatCannotBeRead) {
  const Model model = twoJointModel();
  const auto path = test_support::scratchFolderPath("tipover_state") += ".json";
  std::ofstream(path) << R"({"q": [0.25, 0.1], "slope_deg": 90e-1})";
  const State state = readStateFile(model, path.string());
  EXPECT_EQ(state.q, Eigen::Vector2d(0.25, 0.1));
  EXPECT_DOUBLE_EQ(state.slope, 9.0 * kPi / 180.0);
  std::filesystem::remove(path);

  try {
    (void)readStateFile(model, path.string());
    FAIL() << "a missing file was read";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              path.string() + ": cannot open: No such file or directory");
  }
}

// URDF's rpy: rotation = Rz(yaw) Ry(pitch) Rx(roll), built here with Eigen's AngleAxis.
Mat3 fromRollPitchYaw(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

TEST(RollPitchYaw, RecoversTheAnglesThatBuiltTheRotation) {
  std::mt19937_64 rng(20190101);
  std::uniform_real_distribution<double> angle(-kPi, kPi), pitch(-kPi / 2 + 1e-3, kPi / 2 - 1e-3);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 rpy(angle(rng), pitch(rng), angle(rng));
    EXPECT_LT((rollPitchYaw(fromRollPitchYaw(rpy)) - rpy).norm(), 1e-9) << rpy.transpose();
  }
}

TEST(RollPitchYaw, AtGimbalLockStillRebuildsTheRotation) {
  for (const double pitch : {kPi / 2, -kPi / 2}) {
    const Mat3 rotation = fromRollPitchYaw(Vec3(0.3, pitch, -0.7));
    EXPECT_LT((fromRollPitchYaw(rollPitchYaw(rotation)) - rotation).norm(), 1e-9);
  }
}

using Json = nlohmann::json;

std::set<std::string> keysOf(const Json& object) {
  std::set<std::string> keys;
  for (const auto& [key, value] : object.items()) keys.insert(key);
  return keys;
}

void expectVector(const Json& value, const Eigen::VectorXd& expected) {
  ASSERT_TRUE(value.is_array());
  ASSERT_EQ(value.size(), static_cast<std::size_t>(expected.size()));
  for (Eigen::Index i = 0; i < expected.size(); ++i) EXPECT_EQ(value[i].get<double>(), expected[i]);
}

void expectVector(const Json& value, const std::vector<double>& expected) {
  expectVector(value, Eigen::Map<const Eigen::VectorXd>(
                          expected.data(), static_cast<Eigen::Index>(expected.size())));
}

TEST(ModelJson, DescribesTheRobotWithoutPayload) {
  LoadedRobot robot(twoJointModel());
  robot.detected = {"platform: 'base', the URDF's root link"};
  robot.warnings = {{"robot.urdf", "link 'tool'", "no <inertial>"}};
  const Json json = Json::parse(modelJson(robot));

  EXPECT_EQ(keysOf(json),
            (std::set<std::string>{"mass", "com", "platform_link", "arm_root_link", "joints",
                                   "mimics", "tool_link", "tools", "ik_joints", "avoidance_joints",
                                   "frame_M", "frame_R", "drive", "wheels", "polygon",
                                   "contact_names", "detected", "warnings", "initial_state"}));
  EXPECT_EQ(json["drive"], toString(robot.model.drive()));
  EXPECT_TRUE(json["initial_state"].is_null());
  EXPECT_EQ(Json::parse(modelJson(robot, "states/q0-rest.json"))["initial_state"],
            "states/q0-rest.json");
  // Mass and COM by hand at q = 0 (all rotations identity): the shoulder body sits 0.1 above
  // O_R, the slide body 0.3 further along x; the payload is left out.
  const Model& m = robot.model;
  const Vec3 shoulderOrigin = m.originR() + Vec3(0.0, 0.0, 0.1);
  const Vec3 slideOrigin = shoulderOrigin + Vec3(0.3, 0.0, 0.0);
  const double mass = 40.0 + 3.0 + 2.0 + 1.0;
  const Vec3 com =
      (40.0 * m.platform().com + 3.0 * (m.originR() + m.armRoot().com) +
       2.0 * (shoulderOrigin + m.armBodies()[0].com) + 1.0 * (slideOrigin + m.armBodies()[1].com)) /
      mass;
  EXPECT_NEAR(json["mass"].get<double>(), mass, 1e-12);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(json["com"][k].get<double>(), com[k], 1e-12);

  EXPECT_EQ(json["platform_link"], "base");
  EXPECT_EQ(json["arm_root_link"], "arm_base");
  EXPECT_EQ(json["tool_link"], "tool");
  EXPECT_EQ(json["tools"], Json::array({"tool"}));
  // Both joints carry the tool and have a gain: the IK and the avoidance move both.
  EXPECT_EQ(json["ik_joints"], Json::array({"shoulder", "slide"}));
  EXPECT_EQ(json["avoidance_joints"], Json::array({"shoulder", "slide"}));
  ASSERT_EQ(json["joints"].size(), 2u);
  EXPECT_EQ(json["mimics"], Json::array());
  EXPECT_EQ(json["joints"][0], Json({{"name", "shoulder"},
                                     {"type", "revolute"},
                                     {"lower", -kPi / 2},
                                     {"upper", kPi / 2},
                                     {"velocity", 2.0},
                                     {"effort", 50.0},
                                     {"hangs_from", nullptr}}));
  EXPECT_EQ(json["joints"][1], Json({{"name", "slide"},
                                     {"hangs_from", "shoulder"},
                                     {"type", "prismatic"},
                                     {"lower", -0.1},
                                     {"upper", 0.5},
                                     {"velocity", 0.5},
                                     {"effort", nullptr}}));
  EXPECT_EQ(json["frame_M"], Json({{"xyz", {0.0, 0.0, 0.0}}, {"rpy", {0.0, 0.0, 0.0}}}));
  EXPECT_EQ(json["frame_R"], Json({{"xyz", {0.1, 0.0, 0.4}}, {"rpy", {0.0, 0.0, 0.0}}}));
  ASSERT_EQ(json["wheels"].size(), 4u);
  EXPECT_EQ(json["wheels"][1],
            Json({{"link", "wheel"}, {"radius", 0.1}, {"contact", {0.3, -0.25, 0.0}}}));
  EXPECT_EQ(json["polygon"], Json({{-0.3, -0.25}, {0.3, -0.25}, {0.3, 0.25}, {-0.3, 0.25}}));
  EXPECT_EQ(json["detected"], Json({"platform: 'base', the URDF's root link"}));
  EXPECT_EQ(
      json["warnings"],
      Json::array(
          {{{"file", "robot.urdf"}, {"element", "link 'tool'"}, {"message", "no <inertial>"}}}));
}

TEST(ModelJson, WritesThePoseOfFrameMAsUrdfDoes) {
  ModelDescription description = twoJointModel().description();
  const Vec3 rpy(0.1, -0.2, 0.3);
  description.platformToM = {fromRollPitchYaw(rpy), Vec3(0.01, 0.02, -0.1)};
  const LoadedRobot robot(Model{description});
  const Json json = Json::parse(modelJson(robot));
  expectVector(json["frame_M"]["xyz"], Eigen::Vector3d(0.01, 0.02, -0.1));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(json["frame_M"]["rpy"][k].get<double>(), rpy[k], 1e-12);
}

TEST(ReportJson, WritesEveryFieldOfTheReport) {
  const Model model = twoJointModel();
  Report report;
  report.mass = 48.5;
  report.com = Vec3(0.01, -0.02, 0.3);
  report.baseForce = Vec3(1.0, 2.0, -300.0);
  report.baseMoment = Vec3(-4.0, 5.0, 0.5);
  report.tom = {-100.0, -90.0, -80.0, -70.0};
  report.tomMax = -70.0;
  report.tomMaxAxis = 3;
  report.tomOpt = {-85.0, -85.0, -85.0, -85.0};
  report.deltaTom = {-15.0, -5.0, 5.0, 15.0};
  report.sigma = 250.0;
  report.status = TipOverStatus::Avoiding;
  report.reason = StatusReason::InsideTriggerBand;
  report.zmp = Vec2(0.02, -0.01);
  report.zmpDistance = {0.24, 0.28, 0.26, 0.32};
  report.forceAngle = {0.5, 0.6, 0.7, 0.8};
  report.forceAngleMeasure = 240.0;
  report.momentHeight = {1000.0, 900.0, 800.0, 700.0};
  report.momentHeightMeasure = 700.0;
  report.supportForces = {100.0, 110.0, 120.0, 130.0};
  report.tractionForce = Vec2(3.0, -4.0);
  report.normalForce = 460.0;
  report.tractionOk = false;
  report.jointTorque = {12.5, -3.0};
  const Json json = Json::parse(reportJson(model, report));

  EXPECT_EQ(keysOf(json),
            (std::set<std::string>{
                "mass",          "com",          "base_wrench",    "axes",         "tom",
                "tom_max",       "tom_max_axis", "delta_tom",      "sigma",        "status",
                "status_reason", "zmp",          "force_angle",    "mhs",          "support_forces",
                "traction_ok",   "zmp_distance", "traction_force", "normal_force", "tom_opt",
                "axis_names",    "joint_torques"}));
  ASSERT_EQ(json["joint_torques"].size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const Json& torque = json["joint_torques"][i];
    EXPECT_EQ(torque["name"], model.joints()[i].name);
    EXPECT_EQ(torque["torque"].get<double>(), report.jointTorque[i]);
    const double limit = model.joints()[i].effortLimit;
    if (std::isfinite(limit)) {
      EXPECT_EQ(torque["limit"].get<double>(), limit);
      EXPECT_DOUBLE_EQ(torque["ratio"].get<double>(), std::abs(report.jointTorque[i]) / limit);
    } else {
      EXPECT_TRUE(torque["limit"].is_null());
      EXPECT_TRUE(torque["ratio"].is_null());
    }
  }
  EXPECT_EQ(json["axis_names"], Json({"TOA12", "TOA23", "TOA34", "TOA41"}));
  EXPECT_EQ(json["mass"].get<double>(), 48.5);
  expectVector(json["com"], report.com);
  expectVector(json["base_wrench"]["force"], report.baseForce);
  expectVector(json["base_wrench"]["moment"], report.baseMoment);
  expectVector(json["tom"], report.tom);
  EXPECT_EQ(json["tom_max"].get<double>(), -70.0);
  EXPECT_EQ(json["tom_max_axis"].get<int>(), 3);
  expectVector(json["delta_tom"], report.deltaTom);
  expectVector(json["tom_opt"], report.tomOpt);
  EXPECT_EQ(json["sigma"].get<double>(), 250.0);
  EXPECT_EQ(json["status"], "avoiding");
  EXPECT_EQ(json["status_reason"], toString(StatusReason::InsideTriggerBand));
  expectVector(json["zmp"], report.zmp);
  expectVector(json["zmp_distance"], report.zmpDistance);
  expectVector(json["force_angle"]["per_axis"], report.forceAngle);
  EXPECT_EQ(json["force_angle"]["measure"].get<double>(), 240.0);
  expectVector(json["mhs"]["per_axis"], report.momentHeight);
  EXPECT_EQ(json["mhs"]["measure"].get<double>(), 700.0);
  expectVector(json["support_forces"], report.supportForces);
  EXPECT_EQ(json["traction_ok"], false);
  expectVector(json["traction_force"], report.tractionForce);
  EXPECT_EQ(json["normal_force"].get<double>(), 460.0);

  // Axis i runs from polygon vertex i to vertex i + 1, the last one back to vertex 0.
  ASSERT_EQ(json["axes"].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    expectVector(json["axes"][i][0], model.polygon()[i]);
    expectVector(json["axes"][i][1], model.polygon()[(i + 1) % 4]);
  }
}

TEST(ReportJson, WritesANumberThatIsNotFiniteAsNull) {
  const Model model = twoJointModel();
  Workspace workspace = makeWorkspace(model);
  Report report = workspace.report;
  report.zmp = Vec2(std::nan(""), kInf);
  const Json json = Json::parse(reportJson(model, report));
  EXPECT_EQ(json["zmp"], Json({nullptr, nullptr}));
}

}  // namespace
}  // namespace tipover
