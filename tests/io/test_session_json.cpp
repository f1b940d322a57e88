// Sessions in io: the files today's Tipover Studio writes still load, a session reads back
// what was written, and a broken file is refused with one line naming the file and the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "tipover/io/json_io.hpp"
#include "tipover/io/session_json.hpp"

using namespace tipover;

namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// What the QJson writer of version 1 wrote (keys sorted, four-space indent), a file scenario.
const char* const kWrittenByQt = R"({
    "avoidance": {
        "period_s": 0.002,
        "scheme": 2
    },
    "format": "tipover-studio-session",
    "model": {
        "package_paths": [
            "/opt/ros"
        ],
        "profile": "",
        "urdf": "/robots/x.urdf"
    },
    "scenario": {
        "file": "runs/brake.json",
        "time_s": 1.5
    },
    "state": {
        "q": [0.1, 0.2]
    },
    "version": 1,
    "view": {
        "distance": 3.5,
        "pitch": 0.4,
        "target": [0, 0, 0.4000000059604645],
        "yaw": -0.8999999761581421
    }
}
)";

std::string problemWith(const std::string& text) {
  try {
    (void)parseSessionJson(text, "s.json");
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "s.json");
    return error.key() + ": " + error.what();
  }
  ADD_FAILURE() << "accepted: " << text;
  return {};
}

}  // namespace

TEST(SessionJson, TheShippedSessionsLoad) {
  const std::string dir = TIPOVER_SESSIONS_DIR;
  const Session scenario = parseSessionJson(readText(dir + "/paper-case3-scheme2.json"), "a.json");
  EXPECT_EQ(scenario.urdf, "paper-wmm");
  ASSERT_TRUE(scenario.scenario);
  EXPECT_EQ(scenario.scenario->paperCase, 3);
  EXPECT_EQ(scenario.scenario->scheme, AvoidanceScheme::ArmAdjustment);
  EXPECT_EQ(scenario.scenario->time, 1.0);
  EXPECT_EQ(scenario.scenario->lambda, kPaperCase1DefaultLambda);
  const Session near = parseSessionJson(readText(dir + "/paper-wmm-near-tipping.json"), "b.json");
  EXPECT_EQ(near.avoidance.scheme, AvoidanceScheme::ArmAndPlatform);
  EXPECT_EQ(near.avoidance.period, 0.001);
  EXPECT_FALSE(near.view);
  EXPECT_NE(near.stateJson.find("\"mass\":20.0"), std::string::npos) << near.stateJson;
}

TEST(SessionJson, WhatTheQtWriterWroteLoads) {
  const Session s = parseSessionJson(kWrittenByQt, "/home/u/sessions/s.json");
  EXPECT_EQ(s.urdf, "/robots/x.urdf");
  EXPECT_EQ(s.packagePaths, std::vector<std::string>{"/opt/ros"});
  EXPECT_EQ(s.avoidance.period, 0.002);
  ASSERT_TRUE(s.view);
  EXPECT_EQ(*s.view->distance, 3.5);
  EXPECT_EQ(s.view->target.z(), 0.4000000059604645);
  ASSERT_TRUE(s.scenario);
  EXPECT_EQ(s.scenario->file, "/home/u/sessions/runs/brake.json");
  EXPECT_EQ(s.scenario->time, 1.5);
}

TEST(SessionJson, ReadsBackWhatItWrites) {
  Session s = parseSessionJson(kWrittenByQt, "s.json");
  s.scenario = SessionScenario{1, AvoidanceScheme::None, 0.15, "", 2.25};
  s.basePlate = BasePlateRequest{0.6, std::nullopt};
  const Session again = parseSessionJson(sessionJson(s), "s.json");
  ASSERT_TRUE(again.basePlate);
  EXPECT_EQ(again.basePlate->width, 0.6);
  EXPECT_FALSE(again.basePlate->depth);
  s.basePlate = BasePlateRequest{};
  EXPECT_TRUE(parseSessionJson(sessionJson(s), "s.json").basePlate);
  EXPECT_EQ(again.urdf, s.urdf);
  EXPECT_EQ(again.stateJson, s.stateJson);
  EXPECT_EQ(again.avoidance.scheme, s.avoidance.scheme);
  EXPECT_EQ(again.view->yaw, s.view->yaw);
  EXPECT_EQ(again.scenario->paperCase, 1);
  EXPECT_EQ(again.scenario->lambda, 0.15);
  EXPECT_EQ(again.scenario->time, 2.25);
}

TEST(SessionJson, TheStateIsWrittenInTheStateFormat) {
  const LoadedRobot robot = loadRobot({builtinModelUrdf("paper-wmm"), "", {}, {}});
  State state = makeState(robot.model);
  state.q[1] = 0.5;
  state.slope = 0.1;
  state.payload.mass = 2.0;
  const State back = parseStateJson(robot.model, stateJson(state), "state");
  EXPECT_EQ(back.q, state.q);
  EXPECT_DOUBLE_EQ(back.slope, 0.1);
  EXPECT_EQ(back.payload.mass, 2.0);
}

TEST(SessionJson, ABrokenSessionNamesTheFileAndTheKey) {
  const std::string head = R"({"format": "tipover-studio-session", "version": 1, )";
  EXPECT_EQ(problemWith(R"({"format": "other"})").rfind("format: ", 0), 0u);
  EXPECT_EQ(problemWith(head + R"("model": {"urdf": "x"}})").rfind("state: ", 0), 0u);
  EXPECT_EQ(problemWith(head + R"("model": {"urdf": 3}, "state": {}})").rfind("model.urdf: ", 0),
            0u);
  EXPECT_EQ(problemWith(head + R"("model": {"urdf": "x", "colour": 1}, "state": {}})")
                .rfind("model.colour: ", 0),
            0u);
  EXPECT_EQ(
      problemWith(head + R"("model": {"urdf": "x"}, "state": {}, "view": {"target": [0, 0]}})")
          .rfind("view.target: ", 0),
      0u);
  EXPECT_EQ(
      problemWith(head + R"("model": {"urdf": "x"}, "state": {}, "avoidance": {"scheme": 4}})")
          .rfind("avoidance.scheme: ", 0),
      0u);
  EXPECT_EQ(
      problemWith(
          head +
          R"("model": {"urdf": "x"}, "state": {}, "scenario": {"paper_case": 5, "scheme": 1}})")
          .rfind("scenario.paper_case: ", 0),
      0u);
  const std::string nan = problemWith(
      head + R"("model": {"urdf": "x"}, "state": {}, "view": {"target": [0, 0, NaN]}})");
  EXPECT_NE(nan.find("s.json"), std::string::npos) << nan;
}

TEST(SessionJson, TheMarginsReadBackAndOlderSessionsHaveNone) {
  Session s = parseSessionJson(kWrittenByQt, "s.json");
  EXPECT_FALSE(s.margins);  // written before sessions kept them: the profile's stay
  EXPECT_EQ(sessionJson(s).find("margins"), std::string::npos);
  s.margins = TipOverMargins{-25.0, -350.5};
  const Session again = parseSessionJson(sessionJson(s), "s.json");
  ASSERT_TRUE(again.margins);
  EXPECT_EQ(again.margins->tom1, -25.0);
  EXPECT_EQ(again.margins->tom2, -350.5);
}

TEST(SessionJson, MarginsOutOfOrderOrIncompleteAreRefused) {
  const std::string head =
      R"({"format": "tipover-studio-session", "model": {"urdf": "x"}, "state": {}, "margins": )";
  EXPECT_EQ(problemWith(head + R"({"tom1": -600, "tom2": -10}})").rfind("margins.tom2: ", 0), 0u);
  EXPECT_EQ(problemWith(head + R"({"tom1": -10}})").rfind("margins.tom2: ", 0), 0u);
  EXPECT_EQ(problemWith(head + R"({"tom1": -10, "tom2": -600, "x": 1}})").rfind("margins.x", 0),
            0u);
}
