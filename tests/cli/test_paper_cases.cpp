// The paper's simulations (Section V.A) on paper-wmm: the avoidance lowers σ, case 1's
// acceleration against its closed form, case 2's circle, and, through the tipover
// executable, every CSV row within the model's limits, scenario files (a preset written as a
// file gives the preset's numbers; mistakes give one clear line) and Table 3.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli_fixture.hpp"
#include "support/paper_robot.hpp"
#include "tipover/core/paper_cases.hpp"
#include "tipover/core/simulate.hpp"
#include "tipover/io/scenario_json.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
constexpr double kPi = std::numbers::pi;

using test_support::paperRobot;

SimulationSummary summaryOf(int caseNumber, AvoidanceScheme scheme) {
  return simulate(paperRobot(),
                  paperCase(paperRobot(), test_support::paperParameters(), caseNumber, scheme))
      .summary;
}

TEST(PaperCases, AvoidanceLowersTheMeanTomTransfer) {
  for (int caseNumber : {3, 4}) {
    const double held = summaryOf(caseNumber, AvoidanceScheme::None).meanSqrtSigma;
    EXPECT_LT(summaryOf(caseNumber, AvoidanceScheme::ArmAdjustment).meanSqrtSigma, held)
        << "case " << caseNumber;
    EXPECT_LT(summaryOf(caseNumber, AvoidanceScheme::ArmAndPlatform).meanSqrtSigma, held)
        << "case " << caseNumber;
  }
}

// v_x = 0.04 λ t is a constant acceleration a = 0.04 λ: its d'Alembert force −M a acts at the
// system COM, height z_c, and turns about the front axis by −M a z_c. docs/theory.md's hand
// computation at q0: M = 205.74 kg, z_c = 0.35534 m. Forward acceleration unloads the front.
TEST(PaperCases, Case1AccelerationUnloadsTheFrontAxisByTheClosedForm) {
  constexpr double mass = 205.74, comHeight = 0.35534;
  const SimulationHistory atRest =
      simulate(paperRobot(), paperCase(paperRobot(), test_support::paperParameters(), 1,
                                       AvoidanceScheme::None, 0.0))
          .history;
  double previousFront = atRest.tom(0, 0) + 1.0;
  for (double lambda : kPaperCase1Lambdas) {
    const SimulationHistory h =
        simulate(paperRobot(), paperCase(paperRobot(), test_support::paperParameters(), 1,
                                         AvoidanceScheme::None, lambda))
            .history;
    const double expected = atRest.tom(0, 0) - mass * 0.04 * lambda * comHeight;
    for (int k = 0; k < h.samples(); k += 250) {
      EXPECT_NEAR(h.tom(0, k), expected, 1e-4) << "lambda " << lambda << ", sample " << k;
    }
    EXPECT_LT(h.tom(0, 0), previousFront) << "lambda " << lambda;  // decreasing with λ
    previousFront = h.tom(0, 0);
  }
}

// The tool (frame R) against the circle x = 0.1 + 0.05 sin(πt/2), y = 0.1 − 0.05 cos(πt/2),
// z = 0.27, translated to start at the tool's position at q0.
TEST(PaperCases, Case2FollowsTheCircleWithinOneMillimetre) {
  for (AvoidanceScheme scheme : {AvoidanceScheme::None, AvoidanceScheme::ArmAdjustment}) {
    const SimulationHistory h =
        simulate(paperRobot(), paperCase(paperRobot(), test_support::paperParameters(), 2, scheme))
            .history;
    const Vec3 start = h.toolPosition.col(0);
    const auto circle = [](double t) {
      return Vec3(0.1 + 0.05 * std::sin(kPi * t / 2), 0.1 - 0.05 * std::cos(kPi * t / 2), 0.27);
    };
    double worst = 0.0;
    for (int k = 0; k < h.samples(); ++k) {
      const double t = h.time[static_cast<std::size_t>(k)];
      const Vec3 expected = start + circle(t) - circle(0.0);
      worst = std::max(worst, (Vec3(h.toolPosition.col(k)) - expected).norm());
    }
    EXPECT_LT(worst, 1e-3) << toString(scheme);
    // Half a turn in 2 s: the tool ends 0.1 m from where it started, along +y.
    EXPECT_NEAR(h.toolPosition(1, h.samples() - 1) - start.y(), 0.1, 1e-3);
  }
}

using test_support::CliRun;
using test_support::readText;

class PaperCli : public test_support::CliFixture {};

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) cells.push_back(cell);
  return cells;
}

TEST_F(PaperCli, EveryCsvRowIsWithinTheModelsLimits) {
  const Model& model = paperRobot();
  std::vector<std::string> columns = {"t"};
  for (const char* prefix : {"q", "qd"})
    for (int i = 1; i <= 6; ++i) columns.push_back(prefix + std::to_string(i));
  for (const char* name : {"v_x", "v_y", "w_z"}) columns.push_back(name);
  for (const char* prefix : {"tom_", "dtom_"})
    for (int i = 1; i <= 4; ++i) columns.push_back(prefix + std::to_string(i));
  columns.push_back("sigma");
  columns.push_back("sqrt_sigma");
  for (int i = 1; i <= 4; ++i) columns.push_back("support_" + std::to_string(i));
  for (int i = 1; i <= 6; ++i) columns.push_back("tau_" + std::to_string(i));
  columns.push_back("status");

  for (const char* arguments : {"--case 2 --scheme 2", "--case 3 --scheme 2", "--case 4 --scheme 3",
                                "--case 1 --scheme 3 --lambda 0.1"}) {
    const fs::path csv = dir_ / "run.csv";
    const CliRun result =
        run(std::string("simulate ") + arguments + " --csv '" + csv.string() + "'");
    ASSERT_EQ(result.exitCode, 0) << arguments << "\n" << result.err;
    std::ifstream in(csv);
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    ASSERT_EQ(splitCsvLine(line), columns) << arguments;
    int rows = 0;
    while (std::getline(in, line)) {
      const std::vector<std::string> cells = splitCsvLine(line);
      ASSERT_EQ(cells.size(), columns.size()) << arguments << " row " << rows;
      std::map<std::string, double> value;
      for (std::size_t c = 0; c + 1 < cells.size(); ++c) value[columns[c]] = std::stod(cells[c]);
      for (int i = 0; i < 6; ++i) {
        const ArmJoint& joint = model.joints()[static_cast<std::size_t>(i)];
        const std::string number = std::to_string(i + 1);
        const double q = value[std::string("q").append(number)];
        const double qd = value[std::string("qd").append(number)];
        EXPECT_GE(q, joint.lowerLimit) << arguments << " row " << rows << " joint " << i;
        EXPECT_LE(q, joint.upperLimit) << arguments << " row " << rows << " joint " << i;
        EXPECT_LE(std::abs(qd), joint.velocityLimit)
            << arguments << " row " << rows << " joint " << i;
      }
      const char* platform[] = {"v_x", "v_y", "w_z"};
      for (int k = 0; k < 3; ++k) {
        EXPECT_GE(value[platform[k]], test_support::paperParameters().platformVelocityMin[k])
            << arguments;
        EXPECT_LE(value[platform[k]], test_support::paperParameters().platformVelocityMax[k])
            << arguments;
      }
      EXPECT_TRUE(cells.back() == "safe" || cells.back() == "avoiding" || cells.back() == "stop")
          << cells.back();
      EXPECT_DOUBLE_EQ(value["t"], rows * 1e-3);
      ++rows;
    }
    EXPECT_EQ(rows, 2001) << arguments;
  }
}

// Case 3 under scheme 2, written out in the scenario format, with joint names.
constexpr const char* kCase3Scheme2 = R"({
  "robot": {"model": "paper-wmm"},
  "name": "case 3 as a file",
  "duration": 2.0,
  "time_step": 0.001,
  "initial": {
    "q": {"joint_1": 0.2617993877991494, "joint_2": 1.5707963267948966,
          "joint_3": -2.0943951023931953, "joint_5": 0.5235987755982988},
    "payload": {"mass": 1.0, "com": [0.0, 0.0, 0.05]}
  },
  "platform": [{"start": 0, "velocity": [0.1, 0, 0]}],
  "arm": {"type": "hold"},
  "scheme": 2,
  "gains": {"joints": 1e-4, "platform": [0.2, 0.2, 0.6]},
  "margins": {"tom1": -10, "tom2": -600},
  "rolling_friction": 0.02
})";

TEST_F(PaperCli, AScenarioFileGivesThePresetsNumbers) {
  const fs::path file = write("case3.json", kCase3Scheme2);
  const CliRun fromFile = run("simulate --scenario '" + file.string() + "' --json");
  const CliRun preset = run("simulate --case 3 --scheme 2 --json");
  ASSERT_EQ(fromFile.exitCode, 0) << fromFile.err;
  ASSERT_EQ(preset.exitCode, 0) << preset.err;
  const Json a = Json::parse(fromFile.out), b = Json::parse(preset.out);
  EXPECT_EQ(a["scenario"], "case 3 as a file");
  for (const char* key :
       {"steps", "max_abs_delta_tom", "tom_max", "rms_sqrt_sigma", "mean_sqrt_sigma", "stable"}) {
    EXPECT_EQ(a[key], b[key]) << key;
  }
}

TEST_F(PaperCli, ABadScenarioFileGivesOneLineNamingTheFileAndTheKey) {
  struct Case {
    std::string text;
    std::string expected;  // after "tipover: <file>: "
  };
  const std::string base = kCase3Scheme2;
  const auto replaced = [&base](const std::string& from, const std::string& to) {
    std::string text = base;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  const std::vector<Case> cases = {
      {replaced("\"joint_5\"", "\"joint_7\""), "initial.q.joint_7: no arm joint of that name"},
      {replaced("\"scheme\": 2", "\"scheme\": 4"), "scheme: expected 1"},
      {replaced("\"scheme\": 2", "\"schema\": 2"), "schema: unknown key"},
      {replaced("\"type\": \"hold\"", "\"type\": \"wave\""), "arm.type: 'wave' is not one of"},
      {replaced("[0.1, 0, 0]", "[0.1, 0]"), "platform[0].velocity: expected 3 numbers, got 2"},
      {replaced("\"duration\": 2.0", "\"duration\": \"long\""), "duration: expected a number"},
      {replaced("\"time_step\": 0.001", "\"time_step\": -1"), "time_step: must be positive"},
      {replaced("\"joint_1\": 0.26", "\"joint_1\": 9.26"), "initial.q[0] (joint_1)"},
      {replaced("\"margins\"", "\"rolling_friction\": 0, \"margins\""),
       "rolling_friction: given twice"},
      {replaced("{\"model\": \"paper-wmm\"}", "{\"modle\": \"paper-wmm\"}"),
       "robot.modle: unknown key"},
      {replaced("\"hold\"}", "\"hold\""), "line "},
  };
  for (const Case& c : cases) {
    const fs::path file = write("bad.json", c.text);
    const CliRun result = run("simulate --scenario '" + file.string() + "'");
    EXPECT_EQ(result.exitCode, 2) << c.expected;
    const std::string prefix = "tipover: " + file.string() + ": ";
    EXPECT_EQ(result.err.rfind(prefix + c.expected, 0), 0u) << result.err;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    EXPECT_EQ(result.out, "");
  }
}

TEST_F(PaperCli, Table3HasThePapersThreeRowsBesideOurs) {
  const CliRun result = run("paper table3 --json");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const Json rows = Json::parse(result.out)["rows"];
  ASSERT_EQ(rows.size(), 3u);
  const double paper[3][3] = {
      {14.29, -412.98, 14.29}, {7.22, -420.05, 9.55}, {4.39, -422.88, 8.88}};
  const int cases[3][2] = {{3, 1}, {3, 2}, {4, 3}};
  for (std::size_t r = 0; r < 3; ++r) {
    EXPECT_EQ(rows[r]["case"], cases[r][0]);
    EXPECT_EQ(rows[r]["scheme"], cases[r][1]);
    EXPECT_EQ(rows[r]["paper"]["max_abs_delta_tom"], paper[r][0]);
    EXPECT_EQ(rows[r]["paper"]["tom_max"], paper[r][1]);
    EXPECT_EQ(rows[r]["paper"]["rms_sqrt_sigma"], paper[r][2]);
    EXPECT_EQ(rows[r]["paper"]["stable"], true);
  }
  // Scheme 1 holds q0 at constant speed: the static hand value of docs/theory.md; a constant
  // state, so its end of run is its run maximum.
  EXPECT_NEAR(rows[0]["ours"]["tom_max"].get<double>(), -412.99, 0.01);
  EXPECT_NEAR(rows[0]["ours"]["end_of_run"]["tom_max"].get<double>(),
              rows[0]["ours"]["tom_max"].get<double>(), 1e-9);
  for (std::size_t r = 0; r < 3; ++r) {
    const Json& end = rows[r]["ours"]["end_of_run"];
    EXPECT_LE(end["tom_max"].get<double>(), rows[r]["ours"]["tom_max"].get<double>());
    EXPECT_LE(end["max_abs_delta_tom"].get<double>(),
              rows[r]["ours"]["max_abs_delta_tom"].get<double>());
    EXPECT_GT(end["sqrt_sigma"].get<double>(), 0.0);
  }
  // The arm's x position is reported as fitted: the static hand fit of docs/theory.md.
  const Json armX = Json::parse(result.out)["x_R"];
  EXPECT_EQ(armX["fitted"], true);
  EXPECT_NEAR(armX["value"].get<double>(), 0.1154, 1e-9);

  const CliRun text = run("paper table3");
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("run max"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("x_R = 0.1154 m: fitted"), std::string::npos) << text.out;
}

TEST_F(PaperCli, FiguresAreWrittenAsCsv) {
  const fs::path fig5a = dir_ / "fig5a.csv", fig6 = dir_ / "fig6.csv";
  ASSERT_EQ(run("paper fig5a --csv '" + fig5a.string() + "'").exitCode, 0);
  ASSERT_EQ(run("paper fig6 --csv '" + fig6.string() + "'").exitCode, 0);
  std::ifstream in5(fig5a), in6(fig6);
  std::string header5, header6;
  std::getline(in5, header5);
  std::getline(in6, header6);
  EXPECT_EQ(
      header5,
      "t,tom_1_lambda_0,tom_1_lambda_0.05,tom_1_lambda_0.1,tom_1_lambda_0.15,tom_1_lambda_0.2");
  EXPECT_EQ(splitCsvLine(header6).size(), 1u + 3u * (4 + 4 + 4 + 6 + 6 + 1));
  EXPECT_EQ(header6.rfind("t,case3_scheme1_tom_1,", 0), 0u);

  // Fig. 5(b)-(h): per run 4 drive torques, 6 joint torques, q and qd; 2 s at 1 ms.
  const fs::path fig5 = dir_ / "fig5.csv";
  ASSERT_EQ(run("paper fig5 --csv '" + fig5.string() + "'").exitCode, 0);
  std::ifstream in(fig5);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(splitCsvLine(header).size(), 1u + 3u * (4 + 6 + 6 + 6));
  EXPECT_EQ(
      header.rfind("t,case1_drive_1,case1_drive_2,case1_drive_3,case1_drive_4,case1_tau_1,", 0),
      0u);
  EXPECT_NE(header.find(",case2_scheme2_qd6"), std::string::npos);
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 2001);
}

TEST_F(PaperCli, SimulateUsageMistakesExitTwo) {
  for (const char* arguments :
       {"simulate", "simulate --case 3", "simulate --case 5 --scheme 1",
        "simulate --case 3 --scheme 2 --lambda 0.1", "simulate --case x --scheme 1", "paper",
        "paper table4", "paper fig6 --json"}) {
    const CliRun result = run(arguments);
    EXPECT_EQ(result.exitCode, 2) << arguments;
    EXPECT_NE(result.err.find("Usage: tipover"), std::string::npos) << arguments << result.err;
  }
}

}  // namespace
}  // namespace tipover
