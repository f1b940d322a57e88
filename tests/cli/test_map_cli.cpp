// `tipover map` and `tipover batch` as a user runs them: a map in 4 shards through
// `xargs -P 2`, merged, equals the unsharded run byte for byte (CSV, PNG, SVG); the same for a
// batch of 20 scenarios; a cell equals `tipover eval` of its state; bad specs, bad shards and
// mismatched parts are one line naming the key, exit 2, and a refused merge writes nothing.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli_fixture.hpp"

namespace tipover {
namespace {

namespace fs = std::filesystem;
using test_support::CliRun;
using test_support::readText;

constexpr const char* kQ0 =
    R"("q": [0.2617993877991494, 1.5707963267948966, -2.0943951023931953, 0.0, 0.5235987755982988, 0.0])";

std::string spec(const std::string& axes, const std::string& extra = "") {
  return std::string(R"({"robot": {"model": "paper-wmm"}, "base_state": {)") + kQ0 +
         R"(, "platform": {"velocity": [0.2, 0.0, 0.0]}}, "axes": [)" + axes + "]" + extra + "}";
}

const std::string kPayloadSlope = R"({"parameter": "payload_mass", "from": 0, "to": 20, "count": 9},
                                     {"parameter": "slope", "from": 0, "to": 30, "step": 2.5})";

class MapCli : public test_support::CliFixture {
 protected:
  // Runs `command` in the scratch folder with `tipover` as $T; returns the exit status.
  int shell(const std::string& command) const {
    const std::string line =
        "cd '" + dir_.string() + "' && T='" + TIPOVER_CLI_PATH + "' && " + command;
    const int status = std::system(line.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }

  // The command's single line of error, with exit status 2.
  void expectRefused(const std::string& arguments, const std::string& key) const {
    const CliRun result = run(arguments);
    EXPECT_EQ(result.exitCode, 2) << arguments << "\n" << result.err;
    EXPECT_NE(result.err.find(key), std::string::npos)
        << "expected '" << key << "' in: " << result.err;
    EXPECT_EQ(result.err.find('\n'), result.err.size() - 1) << "not one line: " << result.err;
  }
};

TEST_F(MapCli, FourShardsThroughXargsMergeToTheUnshardedRun) {
  write("spec.json", spec(kPayloadSlope, R"(, "outputs": {"margins": true})"));
  ASSERT_EQ(shell("$T map --spec spec.json --csv whole.csv --png whole.png --svg whole.svg --quiet "
                  "> /dev/null"),
            0);
  ASSERT_EQ(
      shell("printf '0\\n1\\n2\\n3\\n' | xargs -P 2 -I{} $T map --spec spec.json --shard {}/4 "
            "--out part-{}.jsonl --quiet > /dev/null"),
      0);
  ASSERT_EQ(
      shell("$T map merge part-2.jsonl part-0.jsonl part-3.jsonl part-1.jsonl --csv merged.csv "
            "--png merged.png --svg merged.svg > /dev/null"),
      0);
  const std::string whole = readText(dir_ / "whole.csv");
  EXPECT_EQ(std::count(whole.begin(), whole.end(), '\n'), 1 + 9 * 13);
  EXPECT_EQ(whole, readText(dir_ / "merged.csv"));
  EXPECT_EQ(readText(dir_ / "whole.png"), readText(dir_ / "merged.png"));
  EXPECT_EQ(readText(dir_ / "whole.svg"), readText(dir_ / "merged.svg"));
  EXPECT_EQ(readText(dir_ / "whole.png").substr(1, 3), "PNG");
}

// The picture's title names the axes as the axes' labels do, not by the spec's keys.
TEST_F(MapCli, ThePictureTitleNamesTheAxesAsTheirLabelsDo) {
  write("spec.json", spec(kPayloadSlope));
  ASSERT_EQ(shell("$T map --spec spec.json --svg map.svg --quiet > /dev/null"), 0);
  const std::string svg = readText(dir_ / "map.svg");
  EXPECT_NE(svg.find("payload mass (kg)"), std::string::npos) << "the x axis's label";
  EXPECT_NE(svg.find("TOM_max of paper-wmm over payload mass × slope<"), std::string::npos)
      << svg.substr(0, 2000);
  EXPECT_EQ(svg.find("payload_mass"), std::string::npos) << "a spec key in the picture";

  write("joint.json",
        spec(R"({"parameter": "joint", "joint": "joint_2", "from": 80, "to": 100, "count": 3})"));
  ASSERT_EQ(shell("$T map --spec joint.json --svg joint.svg --quiet > /dev/null"), 0);
  EXPECT_NE(readText(dir_ / "joint.svg").find("TOM_max of paper-wmm over joint_2<"),
            std::string::npos);
}

TEST_F(MapCli, ACellIsWhatEvalSaysOfItsState) {
  write("spec.json", spec(kPayloadSlope));
  ASSERT_EQ(shell("$T map --spec spec.json --csv map.csv > /dev/null"), 0);
  std::istringstream csv(readText(dir_ / "map.csv"));
  std::string header, row;
  std::getline(csv, header);
  for (int k = 0; k <= 40; ++k) std::getline(csv, row);  // cell 40: i = 4, j = 4
  std::vector<std::string> fields;
  std::stringstream cells(row);
  for (std::string field; std::getline(cells, field, ',');) fields.push_back(field);
  ASSERT_EQ(fields[0], "40");
  EXPECT_EQ(fields[2], "10");  // payload_mass_kg
  EXPECT_EQ(fields[4], "10");  // slope_deg
  const CliRun eval = run("eval --model paper-wmm --state -",
                          std::string("{") + kQ0 + R"(, "platform": {"velocity": [0.2, 0.0, 0.0]},
                          "slope_deg": 10, "payload": {"mass": 10, "com": [0, 0, 0.05]}})");
  ASSERT_EQ(eval.exitCode, 0) << eval.err;
  const nlohmann::json report = nlohmann::json::parse(eval.out);
  EXPECT_EQ(std::stod(fields[6]), report["tom_max"].get<double>());
  EXPECT_EQ(fields[8], report["status"].get<std::string>());
  EXPECT_EQ(std::stod(fields[9]), report["sigma"].get<double>());
}

TEST_F(MapCli, BadSpecsAreOneLineNamingTheKey) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"parameter": "gravity", "from": 0, "to": 1, "count": 3})",
       "axes[0].parameter: unknown parameter 'gravity'"},
      {R"({"parameter": "slope", "from": 5, "to": 5, "count": 3})", "axes[0].to: empty range"},
      {R"({"parameter": "slope", "from": 10, "to": 0, "count": 3})", "axes[0].to: reversed range"},
      {R"({"parameter": "slope", "from": 0, "to": 10, "step": 0})", "axes[0].step: a step of 0"},
      {R"({"parameter": "slope", "from": 0, "to": 10, "count": 1})", "axes[0].count"},
      {R"({"parameter": "joint", "joint": "joint_9", "from": 0, "to": 10, "count": 3})",
       "axes[0].joint"},
      {R"({"parameter": "joint", "joint": "joint_2", "from": 0, "to": 150, "count": 3})",
       "axes[0].to"},
      {R"({"parameter": "slope", "from": 0, "to": 10, "count": 3, "colour": 1})", "axes[0].colour"},
  };
  for (const auto& [axis, key] : cases) {
    write("bad.json", spec(axis));
    expectRefused("map --spec '" + file("bad.json") + "' --csv out.csv", "bad.json: " + key);
  }
  write("spec.json", spec(kPayloadSlope));
  expectRefused("map --spec '" + file("spec.json") + "' --shard 4/4 --out p.jsonl", "--shard");
  expectRefused("map --spec '" + file("spec.json") + "' --shard 1/x --out p.jsonl", "--shard");
  EXPECT_FALSE(fs::exists(dir_ / "out.csv"));
}

TEST_F(MapCli, MergingPartsOfTwoSpecsIsRefusedAndWritesNothing) {
  write("a.json", spec(kPayloadSlope));
  write("b.json", spec(R"({"parameter": "payload_mass", "from": 0, "to": 20, "count": 9},
                          {"parameter": "slope", "from": 0, "to": 31, "step": 2.5})"));
  ASSERT_EQ(shell("$T map --spec a.json --shard 0/2 --out a0.jsonl --quiet > /dev/null && "
                  "$T map --spec a.json --shard 1/2 --out a1.jsonl --quiet > /dev/null && "
                  "$T map --spec b.json --shard 1/2 --out b1.jsonl --quiet > /dev/null"),
            0);
  write("old.csv", "kept\n");
  expectRefused("map merge '" + file("a0.jsonl") + "' '" + file("b1.jsonl") + "' --csv '" +
                    file("old.csv") + "' --png '" + file("new.png") + "'",
                "b1.jsonl: fingerprint: a part of another spec");
  expectRefused("map merge '" + file("a0.jsonl") + "' --csv '" + file("new.csv") + "'",
                "shard 1 of 2 is missing");
  expectRefused("map merge '" + file("a0.jsonl") + "' '" + file("a0.jsonl") + "' --csv '" +
                    file("new.csv") + "'",
                "shard: shard 0 is also");
  EXPECT_EQ(readText(dir_ / "old.csv"), "kept\n");
  EXPECT_FALSE(fs::exists(dir_ / "new.png"));
  EXPECT_FALSE(fs::exists(dir_ / "new.csv"));
  for (const fs::directory_entry& entry : fs::directory_iterator(dir_))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST_F(MapCli, ABatchOfTwentyInFourShardsMergesToTheUnshardedRun) {
  std::string list = "# twenty short runs of the paper robot\n";
  for (int k = 0; k < 20; ++k) {
    std::string name = "s";
    name += std::to_string(k);
    name += ".json";
    std::ostringstream scenario;
    scenario << R"({"robot": {"model": "paper-wmm"}, "duration": 0.05, "scheme": )" << 1 + k % 3
             << R"(, "initial": {)" << kQ0 << R"(, "slope_deg": )" << k
             << R"(}, "platform": [{"velocity": [0.1, 0, 0], "acceleration": [)" << 0.05 * k
             << ", 0, 0]}]}";
    write(name, scenario.str());
    list += name + "\n";
  }
  write("list.txt", list);
  ASSERT_EQ(shell("$T batch --scenarios list.txt --out whole.jsonl --quiet"), 0);
  ASSERT_EQ(shell("printf '0\\n1\\n2\\n3\\n' | xargs -P 2 -I{} $T batch --scenarios list.txt "
                  "--shard {}/4 --out part-{}.jsonl --quiet"),
            0);
  ASSERT_EQ(
      shell(
          "$T batch merge part-3.jsonl part-1.jsonl part-0.jsonl part-2.jsonl --out merged.jsonl"),
      0);
  const std::string whole = readText(dir_ / "whole.jsonl");
  EXPECT_EQ(std::count(whole.begin(), whole.end(), '\n'), 21);
  EXPECT_EQ(whole, readText(dir_ / "merged.jsonl"));
  std::istringstream lines(whole);
  std::string line;
  std::getline(lines, line);
  std::getline(lines, line);
  const nlohmann::json first = nlohmann::json::parse(line);
  EXPECT_EQ(first["index"], 0);
  EXPECT_EQ(first["file"], "s0.json");
  EXPECT_EQ(first["steps"], 50);
  write("s7.json", "{}");  // the list now names another batch
  ASSERT_EQ(shell("$T batch --scenarios list.txt --shard 1/4 --out other-1.jsonl --quiet"), 0);
  expectRefused("batch merge '" + file("part-0.jsonl") + "' '" + file("other-1.jsonl") + "' '" +
                    file("part-2.jsonl") + "' '" + file("part-3.jsonl") + "' --out '" +
                    file("m.jsonl") + "'",
                "fingerprint");
  EXPECT_FALSE(fs::exists(dir_ / "m.jsonl"));
}

}  // namespace
}  // namespace tipover
