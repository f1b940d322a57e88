// Smoke tests of the tipover executable: help and usage errors, `model` and `eval` on the
// built-in paper robot checked against the library run in-process, and one clear stderr line
// with exit code 2 for each kind of bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_fixture.hpp"
#include "support/paper_robot.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/io/json_io.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

using test_support::CliRun;
using test_support::readText;

class Cli : public test_support::CliFixture {};

int lineCount(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

const LoadedRobot& paperRobot() { return test_support::loadedPaperRobot(); }

TEST_F(Cli, HelpExitsZero) {
  for (const char* arguments :
       {"--help", "-h", "model --help", "eval --help", "eval -h --model x"}) {
    const CliRun result = run(arguments);
    EXPECT_EQ(result.exitCode, 0) << arguments;
    EXPECT_EQ(result.out.rfind("Usage: tipover", 0), 0u) << arguments << "\n" << result.out;
    EXPECT_EQ(result.err, "") << arguments;
  }
}

TEST_F(Cli, UsageMistakesExitTwoWithTheUsage) {
  for (const char* arguments :
       {"", "frobnicate", "model", "model --model", "model --model paper-wmm --bogus",
        "eval --model paper-wmm", "eval --model paper-wmm --json --state -"}) {
    const CliRun result = run(arguments);
    EXPECT_EQ(result.exitCode, 2) << arguments;
    EXPECT_EQ(result.err.rfind("tipover: ", 0), 0u) << arguments << "\n" << result.err;
    EXPECT_NE(result.err.find("Usage: tipover"), std::string::npos) << arguments << "\n"
                                                                    << result.err;
    EXPECT_EQ(result.out, "") << arguments;
  }
}

TEST_F(Cli, ModelJsonDescribesTheLoadedRobot) {
  const LoadedRobot robot = paperRobot();
  const Model& model = robot.model;
  const CliRun result = run("model --model paper-wmm --json");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const Json json = Json::parse(result.out);

  ASSERT_EQ(json["joints"].size(), model.joints().size());
  for (std::size_t i = 0; i < model.joints().size(); ++i) {
    EXPECT_EQ(json["joints"][i]["name"], model.joints()[i].name);
    EXPECT_EQ(json["joints"][i]["lower"].get<double>(), model.joints()[i].lowerLimit);
    EXPECT_EQ(json["joints"][i]["upper"].get<double>(), model.joints()[i].upperLimit);
  }
  EXPECT_EQ(json["platform_link"], model.platformLink());
  EXPECT_EQ(json["tool_link"], model.toolLink());
  ASSERT_EQ(json["polygon"].size(), model.polygon().size());
  for (std::size_t i = 0; i < model.polygon().size(); ++i) {
    EXPECT_EQ(json["polygon"][i][0].get<double>(), model.polygon()[i].x());
    EXPECT_EQ(json["polygon"][i][1].get<double>(), model.polygon()[i].y());
  }
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(json["frame_R"]["xyz"][k].get<double>(), model.originR()[k]);

  // The mass without payload is the sum of every body's mass.
  double mass = model.platform().mass + model.armRoot().mass;
  for (const RigidBodyInertia& body : model.armBodies()) mass += body.mass;
  EXPECT_NEAR(json["mass"].get<double>(), mass, 1e-12 * mass);
}

TEST_F(Cli, ModelTextShowsUnits) {
  const CliRun result = run("model --model paper-wmm");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.out.find(" kg"), std::string::npos);
  EXPECT_NE(result.out.find("joint_1"), std::string::npos);
  EXPECT_NE(result.out.find("°"), std::string::npos);
}

TEST_F(Cli, EvalAddsThePayloadToTheMassOfTheModel) {
  const CliRun model = run("model --model paper-wmm --json");
  ASSERT_EQ(model.exitCode, 0) << model.err;
  const CliRun eval =
      run("eval --model paper-wmm --state -", R"({"payload": {"mass": 4.5, "com": [0, 0, 0.1]}})");
  ASSERT_EQ(eval.exitCode, 0) << eval.err;
  EXPECT_NEAR(Json::parse(eval.out)["mass"].get<double>(),
              Json::parse(model.out)["mass"].get<double>() + 4.5, 1e-9);
}

TEST_F(Cli, EvalReportIsTheInProcessEvaluationOfTheState) {
  const LoadedRobot robot = paperRobot();
  const std::string stateText = R"({
    "q": [0.5, 1.2, -1.6, 0.3, 0.6, -0.4], "qd": [0.4, -0.3, 0.5, 0.2, -0.6, 1.0],
    "qdd": [1.0, -0.5, 0.8, 0.0, 0.5, -1.0],
    "platform": {"velocity": [0.3, 0.0, 0.6], "acceleration": [0.1, 0.0, -0.3]},
    "slope_deg": 5, "heading_deg": 90, "tool_wrench": [0, 0, -20, 0, 0, 1.5]})";
  const fs::path stateFile = write("state.json", stateText);
  const CliRun fromFile = run("eval --model paper-wmm --state '" + stateFile.string() + "'");
  ASSERT_EQ(fromFile.exitCode, 0) << fromFile.err;
  EXPECT_EQ(fromFile.err, "");
  const CliRun fromStdin = run("eval --model paper-wmm --state -", stateText);
  EXPECT_EQ(fromStdin.out, fromFile.out);

  const State state = parseStateJson(robot.model, stateText, "state.json");
  Workspace workspace = makeWorkspace(robot.model);
  const Report& report = evaluate(robot.model, robot.parameters, state, workspace);
  const Json json = Json::parse(fromFile.out);
  EXPECT_EQ(json["mass"].get<double>(), report.mass);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(json["com"][k].get<double>(), report.com[k]);
    EXPECT_EQ(json["base_wrench"]["force"][k].get<double>(), report.baseForce[k]);
    EXPECT_EQ(json["base_wrench"]["moment"][k].get<double>(), report.baseMoment[k]);
  }
  const std::size_t axes = robot.model.polygon().size();
  ASSERT_EQ(json["tom"].size(), axes);
  ASSERT_EQ(json["axes"].size(), axes);
  for (std::size_t i = 0; i < axes; ++i) {
    EXPECT_EQ(json["tom"][i].get<double>(), report.tom[i]);
    EXPECT_EQ(json["axes"][i][0][0].get<double>(), robot.model.polygon()[i].x());
    EXPECT_EQ(json["axes"][i][1][1].get<double>(), robot.model.polygon()[(i + 1) % axes].y());
  }
  // TOM_max is the largest TOM, at the axis it names.
  const auto tom = json["tom"].get<std::vector<double>>();
  const auto largest = std::max_element(tom.begin(), tom.end());
  EXPECT_EQ(json["tom_max"].get<double>(), *largest);
  EXPECT_EQ(json["tom_max_axis"].get<long>(), largest - tom.begin());
  EXPECT_EQ(json["status"], toString(report.status));
}

TEST_F(Cli, BadStatesGetOneLineNamingTheFileAndKey) {
  struct Case {
    const char* text;
    const char* message;  // what stderr starts with, after "tipover: <file>: "
  };
  for (const Case& c :
       {Case{R"({"q": [0, 0, 0, "abc", 0, 0]})", R"(q[3]: expected a number, got "abc")"},
        Case{R"({"q": [0, 0, NaN, 0, 0, 0]})", "line 1, column 14: NaN is not a JSON number"},
        Case{R"({"q": [1e999, 0, 0, 0, 0, 0]})", "line 1, column 8: 1e999 is not a finite number"},
        Case{R"({"q": [0, 0, 0, 3, 0, 0]})", "q[3] (joint_4): "},
        Case{R"({"payload": {"mass": -2}})", "payload.mass: "},
        Case{R"({"platform": {"speed": [1, 0, 0]}})", "platform.speed: unknown key"},
        Case{R"({"q": [0, 0]})", "q: expected 6 numbers"},
        Case{R"({"q": )", "line 1, column 7: invalid JSON: "}}) {
    const fs::path file = write("bad.json", c.text);
    const CliRun result = run("eval --model paper-wmm --state '" + file.string() + "'");
    EXPECT_EQ(result.exitCode, 2) << c.text;
    EXPECT_EQ(result.out, "") << c.text;
    EXPECT_EQ(lineCount(result.err), 1) << result.err;
    const std::string prefix = "tipover: " + file.string() + ": " + c.message;
    EXPECT_EQ(result.err.rfind(prefix, 0), 0u) << "expected: " << prefix << "\ngot: " << result.err;
  }
}

TEST_F(Cli, AJointPastItsLimitIsNamedWithTheLimitInDegrees) {
  const CliRun result = run("eval --model paper-wmm --state -", R"({"q": [0, 0, 0, 3, 0, 0]})");
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_EQ(result.err.rfind("tipover: <stdin>: q[3] (joint_4): ", 0), 0u) << result.err;
  EXPECT_NE(result.err.find("upper limit"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("120°"), std::string::npos) << result.err;
}

TEST_F(Cli, UnreadableFilesAndModelsExitTwo) {
  const CliRun missingState =
      run("eval --model paper-wmm --state '" + (dir_ / "none.json").string() + "'");
  EXPECT_EQ(missingState.exitCode, 2);
  EXPECT_EQ(missingState.err, "tipover: " + (dir_ / "none.json").string() +
                                  ": cannot open: No such file or directory\n");

  const CliRun missingModel = run("model --model '" + (dir_ / "none.urdf").string() + "'");
  EXPECT_EQ(missingModel.exitCode, 2);
  EXPECT_EQ(lineCount(missingModel.err), 1) << missingModel.err;
  EXPECT_EQ(missingModel.err.rfind("tipover: " + (dir_ / "none.urdf").string() + ": ", 0), 0u)
      << missingModel.err;

  const CliRun brokenModel =
      run("model --model '" + write("broken.urdf", "<robot name='x'><link").string() + "'");
  EXPECT_EQ(brokenModel.exitCode, 2);
  EXPECT_EQ(lineCount(brokenModel.err), 1) << brokenModel.err;
  EXPECT_NE(brokenModel.err.find("broken.urdf"), std::string::npos) << brokenModel.err;
}

TEST_F(Cli, LoadsAThirdPartyMobileManipulator) {
  const fs::path folder = fs::path(TIPOVER_SHARED_MODELS_DIR) / "husky_ur5";
  const fs::path urdf = folder / "husky_description/urdf/husky_ur5.urdf";
  if (!fs::exists(urdf)) GTEST_SKIP() << "the shared models are absent: " << urdf;
  const std::string model =
      "--model '" + urdf.string() + "' --package-path '" + folder.string() + "'";
  const CliRun description = run("model " + model + " --json");
  ASSERT_EQ(description.exitCode, 0) << description.err;
  EXPECT_EQ(Json::parse(description.out)["joints"].size(), 6u);
  const CliRun eval =
      run("eval " + model + " --state -", R"({"slope_deg": 10, "heading_deg": 45})");
  ASSERT_EQ(eval.exitCode, 0) << eval.err;
  EXPECT_EQ(Json::parse(eval.out)["tom"].size(), 4u);
}

// A tree: the state joints grouped by chain, the mimics, every joint settable by name.
TEST_F(Cli, ListsAndTakesEveryJointOfATree) {
  const std::string model =
      "--model '" + std::string(TIPOVER_TEST_MODELS_DIR) + "/trees/dual_arm.urdf'";
  const CliRun text = run("model " + model);
  ASSERT_EQ(text.exitCode, 0) << text.err;
  for (const char* part :
       {"Arm joints (19, in state order, grouped by chain)", "chain left_shoulder_pan_joint",
        "chain head_pan_joint", "Mimic joints (6", "left_gripper_r_finger_tip_joint"}) {
    EXPECT_NE(text.out.find(part), std::string::npos) << part << "\n" << text.out;
  }
  const Json json = Json::parse(run("model " + model + " --json").out);
  EXPECT_EQ(json["joints"][1]["hangs_from"], "torso_lift_joint");
  EXPECT_EQ(json["mimics"].size(), 6u);
  const CliRun eval = run("eval " + model + " --state -",
                          R"({"q": {"right_elbow_flex_joint": -1.2, "torso_lift_joint": 0.3}})");
  ASSERT_EQ(eval.exitCode, 0) << eval.err;
  EXPECT_EQ(Json::parse(eval.out)["joint_torques"].size(), 19u);
  const CliRun unknown = run("eval " + model + " --state -", R"({"q": {"elbow": 1}})");
  EXPECT_EQ(unknown.exitCode, 2);
  EXPECT_EQ(lineCount(unknown.err), 1) << unknown.err;
  EXPECT_NE(unknown.err.find("q.elbow: no state joint of that name"), std::string::npos)
      << unknown.err;
}

// The joints the IK moves: the chain to the first tool by default, the profile's ik_joints
// else, in the text and the JSON; a bad name in ik_joints is one line, exit 2.
TEST_F(Cli, ReportsTheIkJointsAndRefusesABadOne) {
  const std::string urdf = std::string(TIPOVER_TEST_MODELS_DIR) + "/trees/dual_arm.urdf";
  const Json plain = Json::parse(run("model --model '" + urdf + "' --json").out);
  ASSERT_EQ(plain["ik_joints"].size(), 8u);  // the torso and the left arm's seven
  EXPECT_EQ(plain["ik_joints"][0], "torso_lift_joint");
  EXPECT_EQ(plain["ik_joints"][7], "left_wrist_roll_joint");
  EXPECT_EQ(plain["avoidance_joints"].size(), 19u);
  const std::string profile =
      write("ik.json", R"({"ik_joints": ["left_shoulder_lift_joint", "left_elbow_flex_joint"]})")
          .string();
  const std::string model = "--model '" + urdf + "' --profile '" + profile + "'";
  const Json json = Json::parse(run("model " + model + " --json").out);
  EXPECT_EQ(json["ik_joints"], Json::array({"left_shoulder_lift_joint", "left_elbow_flex_joint"}));
  const CliRun text = run("model " + model);
  const std::string line = text.out.substr(text.out.find("IK joints"));
  EXPECT_EQ(line.substr(0, line.find('\n'))
                .find("2 of 19: left_shoulder_lift_joint, left_elbow_flex_joint  (to "
                      "left_gripper_tool_frame)"),
            18u)  // after the label, padded to "Avoidance joints" and two spaces
      << text.out;
  const std::string bad = write("bad.json", R"({"ik_joints": ["left_wheel_joint"]})").string();
  const CliRun refused = run("model --model '" + urdf + "' --profile '" + bad + "'");
  EXPECT_EQ(refused.exitCode, 2);
  EXPECT_EQ(lineCount(refused.err), 1) << refused.err;
  EXPECT_NE(refused.err.find("ik_joints[0]: joint 'left_wheel_joint' is a wheel, no state joint"),
            std::string::npos)
      << refused.err;
}

// Both grippers are tools: `tipover model` lists them, `eval` takes a payload per tool (more
// mass in the report) and names a key that is no tool on one line, exit 2.
TEST_F(Cli, TakesAPayloadPerToolOfATree) {
  const std::string model =
      "--model '" + std::string(TIPOVER_TEST_MODELS_DIR) + "/trees/dual_arm.urdf'";
  const Json json = Json::parse(run("model " + model + " --json").out);
  ASSERT_EQ(json["tools"].size(), 2u);
  EXPECT_EQ(json["tools"][1], "right_gripper_tool_frame");
  EXPECT_NE(run("model " + model).out.find("left_gripper_tool_frame, right_gripper_tool_frame"),
            std::string::npos);
  const Json bare = Json::parse(run("eval " + model + " --state -", "{}").out);
  const CliRun loaded = run("eval " + model + " --state -",
                            R"({"payloads": {"right_gripper_tool_frame": {"mass": 2.5}}})");
  ASSERT_EQ(loaded.exitCode, 0) << loaded.err;
  EXPECT_NEAR(Json::parse(loaded.out)["mass"].get<double>(), bare["mass"].get<double>() + 2.5,
              1e-9);
  const CliRun notATool =
      run("eval " + model + " --state -", R"({"payloads": {"head_camera_link": {"mass": 1}}})");
  EXPECT_EQ(notATool.exitCode, 2);
  EXPECT_EQ(lineCount(notATool.err), 1) << notATool.err;
  EXPECT_NE(notATool.err.find("payloads.head_camera_link: no tool of that name"), std::string::npos)
      << notATool.err;
}

// ---- Fixed-base arms on a base plate, the initial state, verdicts ----

std::string sharedUrdf(const std::string& relative) {
  return std::string(TIPOVER_SHARED_MODELS_DIR) + "/" + relative;
}

class FixedArmCli : public test_support::CliFixture,
                    public ::testing::WithParamInterface<const char*> {};

TEST_P(FixedArmCli, EvalStandsTheArmOnABasePlate) {
  const std::string urdf = sharedUrdf(GetParam());
  if (!std::filesystem::exists(urdf)) GTEST_SKIP() << "../shared/models is absent: no " << urdf;
  // No state file: the initial state (every joint at 0, clamped into its limits).
  const CliRun refused = run("eval --model '" + urdf + "' --state initial");
  EXPECT_EQ(refused.exitCode, 2);
  EXPECT_EQ(refused.err.rfind("tipover: " + urdf + ": wheels: ", 0), 0u) << refused.err;

  const CliRun onPlate = run("eval --model '" + urdf + "' --base-plate --state initial");
  ASSERT_EQ(onPlate.exitCode, 0) << onPlate.err;
  const nlohmann::json report = nlohmann::json::parse(onPlate.out);
  EXPECT_EQ(report["axes"].size(), 4u);
  EXPECT_EQ(report["verdicts"].size(), 6u);

  // Given sides: the plate's corners are ±W/2, ±D/2 about the root link's origin, frame M
  // on the plate's centre.
  const CliRun sized = run("eval --model '" + urdf + "' --base-plate=0.6x0.5 --state initial");
  ASSERT_EQ(sized.exitCode, 0) << sized.err;
  const nlohmann::json axes = nlohmann::json::parse(sized.out)["axes"];
  EXPECT_EQ(axes[0], nlohmann::json::parse("[[0.3, -0.25], [0.3, 0.25]]"));
  EXPECT_EQ(axes[2], nlohmann::json::parse("[[-0.3, 0.25], [-0.3, -0.25]]"));

  const CliRun model = run("model --model '" + urdf + "' --base-plate --json");
  ASSERT_EQ(model.exitCode, 0) << model.err;
  bool said = false;
  const nlohmann::json description = nlohmann::json::parse(model.out);
  for (const auto& sentence : description["detected"])
    said = said || sentence.get<std::string>().rfind("base plate: ", 0) == 0;
  EXPECT_TRUE(said) << model.out;
}

INSTANTIATE_TEST_SUITE_P(
    SharedArms, FixedArmCli,
    ::testing::Values("ur5_ur10/ur_description/urdf/ur5.urdf",
                      "staubli_tx60/staubli_tx60_support/urdf/tx60.urdf",
                      "panda/example-robot-data/robots/panda_description/urdf/panda.urdf"));

TEST_F(Cli, ABadBasePlateSizeIsAUsageError) {
  const CliRun result = run("eval --model paper-wmm --base-plate=0.6 --state -", "{}");
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("--base-plate: expected WxD"), std::string::npos) << result.err;
}

TEST_F(Cli, TheInitialStateIsTheQ0FileBesideTheUrdf) {
  const CliRun model = run("model --model paper-wmm --json");
  ASSERT_EQ(model.exitCode, 0) << model.err;
  const std::string file = nlohmann::json::parse(model.out)["initial_state"].get<std::string>();
  EXPECT_EQ(std::filesystem::path(file).filename(), "q0-rest.json");
  const CliRun text = run("model --model paper-wmm");
  EXPECT_NE(text.out.find("initial state: " + file + " (eval --state initial)\n"),
            std::string::npos);
  const CliRun initial = run("eval --model paper-wmm --state initial");
  const CliRun fromFile = run("eval --model paper-wmm --state '" + file + "'");
  ASSERT_EQ(initial.exitCode, 0) << initial.err;
  EXPECT_EQ(initial.out, fromFile.out);
  const nlohmann::json verdicts = nlohmann::json::parse(initial.out)["verdicts"];
  EXPECT_EQ(verdicts[0],
            nlohmann::json::parse(
                R"({"criterion": "tom_max", "verdict": "avoiding", "level": "caution"})"));
}

}  // namespace
}  // namespace tipover
