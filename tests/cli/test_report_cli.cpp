// `tipover report` as a user runs it: the PDF's text, read back with pdftotext (poppler-utils),
// holds the robot's name and every TOM value `tipover eval` prints for the same state (rounded
// as the report rounds), and, for a scenario, the TOM_max `tipover simulate` finds; the page
// size pdfinfo reads; bad input is one line and exit 2, with no file written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_fixture.hpp"

namespace tipover {
namespace {

using Json = nlohmann::json;
using test_support::CliRun;

// 'path', quoted for the shell; += sidesteps a false -Wrestrict of GCC 12 on "'" + string.
std::string shellQuoted(const std::filesystem::path& path) {
  std::string text = "'";
  text += path.string();
  return text + "'";
}

std::string twoDecimals(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.2f", value);
  return text;
}

class ReportCli : public test_support::CliFixture {
 protected:
  void SetUp() override {
    CliFixture::SetUp();
    if (std::system("command -v pdftotext >/dev/null 2>&1 && command -v pdfinfo >/dev/null 2>&1"))
      GTEST_SKIP() << "pdftotext and pdfinfo (poppler-utils) are not installed: "
                      "scripts/setup.sh installs them";
  }
  std::string example() const {
    return std::string(TIPOVER_SOURCE_MODELS_DIR) + "/paper-wmm/states/slope5-uphill-pushing.json";
  }
  // The output of a poppler tool run on the PDF.
  std::string poppler(const std::string& tool, const std::filesystem::path& pdf) const {
    const std::filesystem::path text = dir_ / (tool + ".txt");
    const std::string command =
        tool + " " + shellQuoted(pdf) + (tool == "pdftotext" ? " " : " > ") + shellQuoted(text);
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    return test_support::readText(text);
  }
};

TEST_F(ReportCli, StateReportHoldsTheRobotAndEvalsTomValues) {
  const CliRun eval = run("eval --model paper-wmm --state " + shellQuoted(example()));
  ASSERT_EQ(eval.exitCode, 0) << eval.err;
  const Json report = Json::parse(eval.out);

  const std::filesystem::path pdf = dir_ / "report.pdf";
  const CliRun made =
      run("report --model paper-wmm --state " + shellQuoted(example()) + " -o " + shellQuoted(pdf));
  ASSERT_EQ(made.exitCode, 0) << made.err;
  EXPECT_EQ(made.err, "");
  ASSERT_TRUE(std::filesystem::exists(pdf));
  EXPECT_EQ(test_support::readText(pdf).rfind("%PDF-", 0), 0u);

  const std::string text = poppler("pdftotext", pdf);
  EXPECT_NE(text.find("Tip-over report: paper-wmm"), std::string::npos) << text;
  ASSERT_EQ(report["tom"].size(), 4u);
  for (const Json& tom : report["tom"]) {
    const std::string value = twoDecimals(tom.get<double>());
    EXPECT_NE(text.find(value), std::string::npos) << value << "\n" << text;
  }
  EXPECT_NE(text.find("TOM_max"), std::string::npos);
  EXPECT_NE(text.find(twoDecimals(report["tom_max"].get<double>()) + " N·m on TOA24"),
            std::string::npos)
      << text;
  for (const char* section : {"Criteria", "Margins", "Arm joints", "State", "Model and parameters",
                              "TOM_2 (avoidance starts)", "joint_3", "Tipover Studio 0.1.0"})
    EXPECT_NE(text.find(section), std::string::npos) << section;
  EXPECT_NE(poppler("pdfinfo", pdf).find("595 x 842 pts (A4)"), std::string::npos);
}

TEST_F(ReportCli, ScenarioReportIsOfTheLargestTomMaxOnLetterPages) {
  const std::filesystem::path scenario = write("run.json", R"({
    "robot": {"model": "paper-wmm"}, "name": "braking on a slope", "duration": 0.5,
    "initial": {"q": {"joint_2": 1.2, "joint_3": -1.5}, "slope_deg": 5},
    "platform": [{"start": 0, "velocity": [0.3, 0, 0]},
                 {"start": 0.2, "velocity": [0.3, 0, 0], "acceleration": [-1.5, 0, 0]},
                 {"start": 0.4, "velocity": [0, 0, 0]}],
    "arm": {"type": "hold"}, "scheme": 1})");
  const CliRun simulated = run("simulate --scenario " + shellQuoted(scenario) + " --json");
  ASSERT_EQ(simulated.exitCode, 0) << simulated.err;
  const double tomMax = Json::parse(simulated.out)["tom_max"].get<double>();

  const std::filesystem::path pdf = dir_ / "run.pdf";
  const CliRun made = run("report --scenario " + shellQuoted(scenario) + " -o " + shellQuoted(pdf) +
                          " --page letter");
  ASSERT_EQ(made.exitCode, 0) << made.err;
  const std::string text = poppler("pdftotext", pdf);
  EXPECT_NE(text.find(twoDecimals(tomMax) + " N·m on "), std::string::npos) << tomMax << "\n"
                                                                            << text;
  EXPECT_NE(text.find("braking on a slope"), std::string::npos);
  EXPECT_NE(text.find("TOM of each axis against time"), std::string::npos);
  EXPECT_NE(poppler("pdfinfo", pdf).find("612 x 792 pts (letter)"), std::string::npos);
}

TEST_F(ReportCli, BadInputIsOneLineAndExitTwoWithNoFile) {
  const std::string pdf = shellQuoted(dir_ / "bad.pdf");
  const std::string state = " --state " + shellQuoted(example());
  for (const std::string& arguments :
       {"report --model paper-wmm" + state + " -o " + pdf + " --page a5",
        "report --model paper-wmm" + state, "report --model paper-wmm -o " + pdf,
        "report --model paper-wmm" + state + " --scenario x.json -o " + pdf,
        "report --model paper-wmm --state missing.json -o " + pdf,
        "report --model no-such-robot" + state + " -o " + pdf, "report" + state + " -o " + pdf,
        "report --model paper-wmm" + state + " -o " + pdf + " -x"}) {
    const CliRun result = run(arguments);
    EXPECT_EQ(result.exitCode, 2) << arguments << "\n" << result.err;
    EXPECT_EQ(result.err.rfind("tipover: ", 0), 0u) << result.err;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "bad.pdf")) << arguments;
  }
  const CliRun help = run("report --help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("--page a4|letter"), std::string::npos);
}

}  // namespace
}  // namespace tipover
