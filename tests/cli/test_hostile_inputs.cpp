// Huge and tiny numbers through every numeric key of the state and scenario formats (issue
// 12): every output of eval, margins, suggest and simulate is either a verdict made only of
// finite numbers (exit 0) or one line naming the key (exit 2); never exit 0 with a null
// (nlohmann writes NaN and infinity as null), never exit 1 or 3.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "support/cli_fixture.hpp"
#include "support/json_keys.hpp"

namespace tipover {
namespace {

using Json = nlohmann::json;
using test_support::CliRun;
using test_support::keyName;
using test_support::numericKeys;

const double kHostileValues[] = {1e308, 1e30, -1e30, 1e-308, 4.9e-324};

// `value` without what a margin not found leaves empty: beside a "status" other than
// "bounded" (per entry when the statuses are a list, one per heading) its values are null.
Json withoutUnfoundMargins(Json value) {
  if (value.is_array())
    for (Json& item : value) item = withoutUnfoundMargins(item);
  if (!value.is_object()) return value;
  for (auto& [key, item] : value.items()) item = withoutUnfoundMargins(item);
  const auto status = value.find("status");
  if (status == value.end()) return value;
  for (auto& [key, item] : value.items()) {
    if (key == "status") continue;
    if (status->is_string() && *status != "bounded" && item.is_null()) item = "not found";
    if (!status->is_array() || !item.is_array() || item.size() != status->size()) continue;
    for (std::size_t i = 0; i < item.size(); ++i)
      if ((*status)[i] != "bounded" && item[i].is_null()) item[i] = "not found";
  }
  return value;
}

// The first null in `value` (nlohmann writes NaN and infinity as null): its path.
std::string firstNull(const Json& value, const std::string& path = "") {
  if (value.is_null()) return path.empty() ? "(the output)" : path;
  if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i) {
      const std::string found = firstNull(value[i], path + "[" + std::to_string(i) + "]");
      if (!found.empty()) return found;
    }
  }
  if (value.is_object()) {
    for (const auto& [key, item] : value.items()) {
      const std::string found = firstNull(item, path + "." + key);
      if (!found.empty()) return found;
    }
  }
  return {};
}

class HostileNumbers : public test_support::CliFixture {
 protected:
  // `run` of `arguments` with `input` on stdin: exit 0 with no null but for margins not
  // found, or exit 2 with one line naming `key`.
  void expectVerdictOrRefusal(const std::string& arguments, const std::string& input,
                              const std::string& key) {
    const CliRun result = run(arguments, input);
    SCOPED_TRACE(arguments + " with " + input);
    if (result.exitCode == 2) {
      EXPECT_EQ(result.err.find('\n'), result.err.size() - 1) << result.err;
      EXPECT_NE(result.err.find(key), std::string::npos) << result.err << "  lacks " << key;
      return;
    }
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const Json output = Json::parse(result.out);
    EXPECT_EQ(firstNull(withoutUnfoundMargins(output)), "") << result.out;
  }

  void sweep(const Json& document, const std::vector<std::string>& commands) {
    std::vector<std::string> keys;
    numericKeys(document, "", keys);
    for (const std::string& pointer : keys) {
      for (const double value : kHostileValues) {
        Json changed = document;
        changed[Json::json_pointer(pointer)] = value;
        for (const std::string& command : commands)
          expectVerdictOrRefusal(command, changed.dump(), keyName(pointer));
      }
    }
  }
};

const Json kState = Json::parse(R"({
  "q": [0.26, 1.57, -2.09, 0.1, 0.52, 0.1], "qd": [0.1, 0.1, 0.1, 0.1, 0.1, 0.1],
  "qdd": [0.1, 0.1, 0.1, 0.1, 0.1, 0.1],
  "platform": {"velocity": [0.2, 0.1, 0.1], "acceleration": [0.1, 0.1, 0.1]},
  "slope_deg": 5.0, "heading_deg": 10.0,
  "payload": {"mass": 1.0, "com": [0.01, 0.01, 0.05]},
  "tool_wrench": [-30.0, 1.0, 1.0, 1.0, 1.0, 1.0]})");

TEST_F(HostileNumbers, StateKeysGiveAFiniteVerdictOrNameTheKey) {
  sweep(kState, {"eval --model paper-wmm --state -", "margins --model paper-wmm --state - --json",
                 "suggest --model paper-wmm --state - --json"});
}

// A map's cells are the state's evaluations: a CSV of finite numbers, or one line naming the
// key of the base state.
TEST_F(HostileNumbers, MapBaseStateKeysGiveFiniteCellsOrNameTheKey) {
  std::vector<std::string> keys;
  numericKeys(kState, "", keys);
  for (const std::string& pointer : keys) {
    for (const double value : kHostileValues) {
      Json state = kState;
      state[Json::json_pointer(pointer)] = value;
      const Json spec = {
          {"robot", {{"model", "paper-wmm"}}},
          {"base_state", state},
          {"axes", {{{"parameter", "payload_mass"}, {"from", 0}, {"to", 1}, {"step", 1}}}}};
      const std::string specPath = write("spec.json", spec.dump()).string();
      const std::string csvPath = (dir_ / "cells.csv").string();
      const CliRun result = run("map --spec '" + specPath + "' --csv '" + csvPath + "' --quiet");
      SCOPED_TRACE(spec.dump());
      if (result.exitCode == 2) {
        EXPECT_EQ(result.err.find('\n'), result.err.size() - 1) << result.err;
        EXPECT_NE(result.err.find(keyName(pointer)), std::string::npos) << result.err;
        continue;
      }
      ASSERT_EQ(result.exitCode, 0) << result.err;
      const std::string csv = test_support::readText(csvPath);
      for (const char* bad : {"nan", "inf", "null", ",,"})
        EXPECT_EQ(csv.find(bad), std::string::npos) << bad << " in\n" << csv;
    }
  }
}

// A part file's indices and statuses name an axis, a joint or a status, or are refused: never
// a float truncated to an int, an index past the names, or a status no enum has.
TEST_F(HostileNumbers, MapPartIndicesOutOfRangeAreRefused) {
  const Json spec = {{"robot", {{"model", "paper-wmm"}}},
                     {"axes", {{{"parameter", "slope"}, {"from", 0}, {"to", 1}, {"step", 1}}}}};
  const std::string specPath = write("spec.json", spec.dump()).string();
  const std::string partPath = (dir_ / "part.jsonl").string();
  ASSERT_EQ(run("map --spec '" + specPath + "' --shard 0/1 --out '" + partPath + "'").exitCode, 0);
  const std::string part = test_support::readText(partPath);
  const std::size_t cellStart = part.find('\n') + 1, cellEnd = part.find('\n', cellStart);
  const Json cell = Json::parse(part.substr(cellStart, cellEnd - cellStart));
  const std::pair<const char*, Json> changes[] = {
      {"tom_max_axis", 1e30}, {"tom_max_axis", 4},
      {"tom_max_axis", -1},   {"tom_max_axis", 18446744073709551615u},
      {"status", 3},          {"status", 0.5},
      {"torque_joint", 6},    {"torque_joint", -2}};
  for (const auto& [key, value] : changes) {
    Json changed = cell;
    changed[key] = value;
    write("part.jsonl", part.substr(0, cellStart) + changed.dump() + part.substr(cellEnd));
    const CliRun result =
        run("map merge '" + partPath + "' --csv '" + (dir_ / "m.csv").string() + "'");
    EXPECT_EQ(result.exitCode, 2) << key << " " << value << ": " << result.err;
    EXPECT_NE(result.err.find(std::string("line 2: ") + key + ": expected a whole number"),
              std::string::npos)
        << result.err;
  }
}

const Json kToolPathScenario = Json::parse(R"({
  "duration": 0.05, "time_step": 0.01, "scheme": 3,
  "avoidance": {"acceleration_limit": 2, "arm_optimal_rate": 0.05},
  "gains": {"joints": 1, "platform": [1, 1, 1]}, "margins": {"tom1": 30, "tom2": 10},
  "rolling_friction": 0.02,
  "initial": {"q": [0.26, 1.57, -2.09, 0.1, 0.52, 0.1], "slope_deg": 5, "heading_deg": 10,
              "payload": {"mass": 1, "com": [0.01, 0.01, 0.05]},
              "tool_wrench": [-30, 1, 1, 1, 1, 1]},
  "platform": [{"start": 0, "velocity": [0.1, 0.1, 0.1], "acceleration": [0.1, 0.1, 0.1]}],
  "arm": {"type": "tool_path", "center": [0.01, 0.01, 0.01], "amplitude": [0.05, 0.01, 0.01],
          "angular_frequency": [1, 1, 1], "phase": [0.1, 0.1, 0.1], "gain": 20,
          "damping": 0.01}})");

const Json kTrajectoryScenario = Json::parse(R"({
  "duration": 0.05, "time_step": 0.01, "scheme": 2,
  "arm": {"type": "joint_trajectory", "waypoints": [
    {"time": 0.02, "q": [0.3, 1.5, -2.0, 0.1, 0.5, 0.1]},
    {"time": 0.04, "q": {"joint_1": 0.2}}]}})");

TEST_F(HostileNumbers, ScenarioKeysGiveAFiniteVerdictOrNameTheKey) {
  sweep(kToolPathScenario, {"simulate --scenario - --json"});
  sweep(kTrajectoryScenario, {"simulate --scenario - --json"});
}

TEST_F(HostileNumbers, BytesAfterANulAreRefused) {
  for (const char* command : {"eval --model paper-wmm --state -", "simulate --scenario - --json"}) {
    const CliRun result = run(command, std::string("{}\0{\"x\": 1}", 11));
    EXPECT_EQ(result.exitCode, 2) << command << ": " << result.out;
    EXPECT_NE(result.err.find("<stdin>: byte 2: a NUL byte"), std::string::npos) << result.err;
  }
}

TEST_F(HostileNumbers, MoreStepsThanALongHoldsAreRefused) {
  for (const char* scenario :
       {R"({"duration": 1e6, "time_step": 1e-300})", R"({"duration": 1000, "time_step": 1e-6})"}) {
    const CliRun result = run("simulate --scenario - --json", scenario);
    EXPECT_EQ(result.exitCode, 2) << scenario << ": " << result.err;
    EXPECT_NE(result.err.find("duration: more than"), std::string::npos) << result.err;
  }
}

// A URDF urdfdom cannot index (a <link> without a name) is bad input, exit 2; it was a
// std::out_of_range reaching main.
TEST_F(HostileNumbers, UnnamedLinkIsBadInputNotAFailure) {
  const std::string urdf = write("robot.urdf", R"(<robot name="r"><link/>
    <link name="base"><inertial><mass value="1"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link></robot>)")
                               .string();
  const CliRun result = run("model --model '" + urdf + "'");
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_EQ(result.err, "tipover: " + urdf + ": <link> at line 1: has no name\n");
}

}  // namespace
}  // namespace tipover
