// `tipover margins` as a user runs it: its JSON on the README's worked example, checked by
// running `tipover eval` on the state moved by a margin; the table; bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_fixture.hpp"

namespace tipover {
namespace {

using Json = nlohmann::json;
using test_support::CliRun;

class MarginsCli : public test_support::CliFixture {
 protected:
  std::string example() const {
    return std::string(TIPOVER_SOURCE_MODELS_DIR) + "/paper-wmm/states/slope5-uphill-pushing.json";
  }
};

// The worked example with the platform's forward acceleration set to `ax`.
std::string exampleWithAcceleration(const std::string& ax) {
  return R"({"q": [0.2617993877991494, 1.5707963267948966, -2.0943951023931953, 0.0,
                   0.5235987755982988, 0.0],
             "platform": {"velocity": [0.2, 0.0, 0.0], "acceleration": [)" +
         ax + R"(, 0.0, 0.0]},
             "slope_deg": 5.0,
             "tool_wrench": [-30.0, 0.0, 0.0, 0.0, 0.0, 0.0]})";
}

TEST_F(MarginsCli, JsonMarginIsWhereEvalReachesTheThreshold) {
  const CliRun result = run("margins --model paper-wmm --state '" + example() + "' --json");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const Json margins = Json::parse(result.out);
  EXPECT_EQ(margins["thresholds"]["stop"], -10.0);
  EXPECT_EQ(margins["slope_by_heading"]["heading_deg"].size(), 72u);
  const Json& braking = margins["acceleration_backward"]["tipping"];
  ASSERT_EQ(braking["status"], "bounded");
  EXPECT_EQ(braking["axis_name"], "TOA12");  // braking tips it forward

  // The value as the JSON wrote it, all 17 digits.
  const CliRun moved =
      run("eval --model paper-wmm --state -", exampleWithAcceleration(braking["value"].dump()));
  ASSERT_EQ(moved.exitCode, 0) << moved.err;
  const Json report = Json::parse(moved.out);
  EXPECT_NEAR(report["tom_max"].get<double>(), 0.0, 1e-6);
  EXPECT_EQ(report["tom_max_axis"], 0);

  // At the payload's place (the tool above the polygon) no mass tips it: null and a reason.
  const Json& payload = margins["payload_mass"]["tipping"];
  EXPECT_EQ(payload["status"], "unbounded");
  EXPECT_TRUE(payload["change"].is_null());
  EXPECT_NE(payload["reason"].get<std::string>().find("10000 kg"), std::string::npos);
}

TEST_F(MarginsCli, TableNamesEveryQuantity) {
  const CliRun result = run("margins --model paper-wmm --state - --tool-force-direction 1,0,0",
                            exampleWithAcceleration("0.1"));
  ASSERT_EQ(result.exitCode, 0) << result.err;
  for (const char* expected :
       {"before avoidance", "before stop", "before tipping", "payload mass, kg more",
        "tool force along (1, 0, 0), N more", "braking", "yaw rate left", "turning radius right",
        "worst heading", "none up to 10000", "passed", "(TOA12)"}) {
    EXPECT_NE(result.out.find(expected), std::string::npos) << expected << "\n" << result.out;
  }
  EXPECT_EQ(result.err, "");
}

TEST_F(MarginsCli, BadInputIsOneLineNamingTheKeyAndExitTwo) {
  for (const char* direction : {"1,2", "0,0,0", "1,x,0", "1,0,0,", "nan,0,1"}) {
    const CliRun result =
        run("margins --model paper-wmm --state - --tool-force-direction " + std::string(direction),
            "{}");
    EXPECT_EQ(result.exitCode, 2) << direction;
    EXPECT_EQ(result.err.rfind("tipover: --tool-force-direction: ", 0), 0u) << result.err;
    EXPECT_EQ(result.out, "");
  }
  const CliRun missing = run("margins --model paper-wmm");
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_EQ(missing.err.rfind("tipover: --state is required\n", 0), 0u) << missing.err;

  const CliRun badState = run("margins --model paper-wmm --state -", R"({"slope_deg": "steep"})");
  EXPECT_EQ(badState.exitCode, 2);
  EXPECT_EQ(badState.err.find('\n'), badState.err.size() - 1) << badState.err;
  EXPECT_NE(badState.err.find("slope_deg"), std::string::npos) << badState.err;
}

TEST_F(MarginsCli, HelpExitsZero) {
  const CliRun result = run("margins --help");
  EXPECT_EQ(result.exitCode, 0);
  EXPECT_EQ(result.out.rfind("Usage: tipover margins", 0), 0u) << result.out;
  EXPECT_NE(result.out.find("--tool-force-direction"), std::string::npos);
}

}  // namespace
}  // namespace tipover
