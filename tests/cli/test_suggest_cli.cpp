// `tipover suggest` as a user runs it: its next_state, fed to `tipover eval`, gives the
// predicted numbers; the plan is no worse than next_state_without; bad input is one line.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_fixture.hpp"

namespace tipover {
namespace {

using Json = nlohmann::json;
using test_support::CliRun;

class SuggestCli : public test_support::CliFixture {
 protected:
  std::string example() const {
    return std::string(TIPOVER_SOURCE_MODELS_DIR) + "/paper-wmm/states/slope5-uphill-pushing.json";
  }
};

TEST_F(SuggestCli, NextStateEvaluatesToThePrediction) {
  for (const std::string scheme : {"2", "3"}) {
    SCOPED_TRACE("scheme " + scheme);
    const CliRun result =
        run("suggest --model paper-wmm --state '" + example() + "' --scheme " + scheme + " --json");
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const Json s = Json::parse(result.out);
    EXPECT_EQ(s["status"], "avoiding");
    for (const char* which : {"next_state", "next_state_without"}) {
      const CliRun eval = run("eval --model paper-wmm --state -", s[which].dump());
      ASSERT_EQ(eval.exitCode, 0) << eval.err;
      const Json report = Json::parse(eval.out);
      const Json& predicted =
          s[std::string(which) == "next_state" ? "predicted" : "predicted_without"];
      const double sigma = predicted["sigma"], tomMax = predicted["tom_max"];
      EXPECT_NEAR(report["sigma"].get<double>(), sigma, 1e-9 * std::abs(sigma)) << which;
      EXPECT_NEAR(report["tom_max"].get<double>(), tomMax, 1e-9 * std::abs(tomMax)) << which;
    }
    EXPECT_LE(s["predicted"]["tom_max"].get<double>(),
              s["predicted_without"]["tom_max"].get<double>());
    EXPECT_LE(s["horizon"]["tom_max"].get<double>(), s["horizon"]["tom_max_without"].get<double>());
    EXPECT_EQ(s["horizon"]["seconds"], 0.2);
  }
}

// The issue's "stop" state: a 20 kg payload, 15° slope facing downhill, braking at 1 m/s².
TEST_F(SuggestCli, AtStopTheRecoveryStateEvaluatesToItsPredictionBelowTom1) {
  const std::string stop =
      R"({"q": [0, 1.5707963267948966, -0.2, 0, 0.3, 0], "slope_deg": 15, "heading_deg": 180,)"
      R"( "platform": {"velocity": [0.3, 0, 0], "acceleration": [-1, 0, 0]},)"
      R"( "payload": {"mass": 20, "com": [0, 0, 0.05]}})";
  const CliRun result = run("suggest --model paper-wmm --state - --json", stop);
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const Json s = Json::parse(result.out);
  EXPECT_EQ(s["status"], "stop");
  const Json& recovery = s["recovery"];
  ASSERT_TRUE(recovery.is_object()) << result.out;
  EXPECT_EQ(recovery["reaches_safe"], true);
  const double tomMax = recovery["tom_max"];
  EXPECT_LT(tomMax, -10.0);  // the profile's TOM_1
  EXPECT_LT(tomMax, s["tom_max"].get<double>());
  const CliRun eval = run("eval --model paper-wmm --state -", recovery["state"].dump());
  ASSERT_EQ(eval.exitCode, 0) << eval.err;
  EXPECT_NEAR(Json::parse(eval.out)["tom_max"].get<double>(), tomMax, 1e-9 * std::abs(tomMax));
  // Never reversing through zero speed.
  EXPECT_GE(recovery["state"]["platform"]["velocity"][0].get<double>(), 0.0);

  const CliRun text = run("suggest --model paper-wmm --state -", stop);
  EXPECT_NE(text.out.find("recovery        TOM_max below TOM_1 after"), std::string::npos)
      << text.out;
}

TEST_F(SuggestCli, BadInputIsOneLineNamingTheKey) {
  const std::string state = "--state '" + example() + "'";
  // States on standard input: q[1] outside its limits, a rate above the profile's 2 rad/s
  // rate limit, a platform velocity above its ξ_max of 0.4 m/s.
  const std::string farQ = R"({"q": [0, 99, 0, 0, 0, 0]})";
  const std::string fastJoint = R"({"q": [0, 1.5, -2, 0, 0.5, 0], "qd": [9, 0, 0, 0, 0, 0]})";
  const std::string fastPlatform =
      R"({"q": [0, 1.5, -2, 0, 0.5, 0], "platform": {"velocity": [9, 0, 0]}})";
  const struct {
    std::string arguments, input, key;
  } cases[] = {
      {"--model paper-wmm " + state + " --horizon 0", "", "--horizon"},
      {"--model paper-wmm " + state + " --horizon nan", "", "--horizon"},
      {"--model paper-wmm " + state + " --horizon -1", "", "--horizon"},
      {"--model paper-wmm " + state + " --scheme 4", "", "--scheme"},
      {"--model paper-wmm " + state + " --scheme 2.5", "", "--scheme"},
      {"--model paper-wmm " + state + " --scheme two", "", "--scheme"},
      {"--model paper-wmm --state -", farQ, "q[1]"},
      {"--model paper-wmm --state -", fastJoint, "qd[0]"},
      {"--model paper-wmm --state -", fastPlatform, "platform.velocity[0]"},
  };
  for (const auto& c : cases) {
    const CliRun result = run("suggest " + c.arguments, c.input);
    EXPECT_EQ(result.exitCode, 2) << c.arguments;
    EXPECT_NE(result.err.find(c.key), std::string::npos) << result.err;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    EXPECT_EQ(result.out, "");
  }
}

}  // namespace
}  // namespace tipover
