// The app layer both programs use: one order for model names, the robot a scenario names,
// base plates through the loader, the initial state and the criteria's verdicts.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "support/scratch_folder.hpp"
#include "tipover/app/robot.hpp"
#include "tipover/app/verdicts.hpp"
#include "tipover/loader/base_plate.hpp"

namespace fs = std::filesystem;
using namespace tipover;

namespace {

constexpr double kTolerance = 1e-12;

// A 2-joint arm on a box base and no wheels: the box spans x ∈ [−0.10, 0.20],
// y ∈ [−0.12, 0.12], z ∈ [−0.05, 0.05] in the base link frame.
std::string armOnBox() {
  std::ifstream in(TIPOVER_TEST_MODELS_DIR "/box_arm/box_arm.urdf", std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class AppTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test_support::scratchFolderPath("tipover_app");
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return (dir_ / name).string();
  }
  fs::path dir_;
};

void expectPolygon(const Model& model, const std::vector<Vec2>& expected) {
  ASSERT_EQ(model.polygon().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_LT((model.polygon()[i] - expected[i]).norm(), kTolerance) << "vertex " << i;
}

}  // namespace

TEST_F(AppTest, AnExistingFileComesBeforeABuiltInName) {
  const std::string file = write("paper-wmm", "<robot/>");
  EXPECT_EQ(resolveModel(file), file);
  EXPECT_EQ(resolveModel("paper-wmm"), builtinModelUrdf("paper-wmm"));
  EXPECT_FALSE(builtinModelUrdf("paper-wmm").empty());
  try {
    (void)resolveModel("no-such-model");
    FAIL() << "neither a file nor a built-in model";
  } catch (const ModelError& error) {
    EXPECT_EQ(std::string(error.what()),
              "no-such-model: --model: no such file, and no built-in model of that name");
  }
  try {
    (void)resolveModel("no-such-model", "scenario.json", "robot.model");
    FAIL() << "neither a file nor a built-in model";
  } catch (const ModelError& error) {
    EXPECT_EQ(error.file(), "scenario.json");
    EXPECT_EQ(error.element(), "robot.model");
  }
}

TEST(SimulationRobot, GivenModelThenTheScenariosThenThePaperRobot) {
  RobotRequest given;
  given.packagePaths = {"/given"};
  ScenarioRobot named{"other.urdf", "other.profile.json", {"/named"}};
  const RobotRequest fromScenario = simulationRobot(given, named);
  EXPECT_EQ(fromScenario.model, "other.urdf");
  EXPECT_EQ(fromScenario.profile, "other.profile.json");
  EXPECT_EQ(fromScenario.packagePaths, (std::vector<std::string>{"/given", "/named"}));
  EXPECT_EQ(simulationRobot(given, {}).model, "paper-wmm");
  given.model = "mine.urdf";
  EXPECT_EQ(simulationRobot(given, named).model, "mine.urdf");
  EXPECT_EQ(simulationRobot(given, named).profile, "");
}

TEST(SimulationRobot, AnUnknownModelTheScenarioNamesIsNamedInTheScenario) {
  try {
    (void)simulationLoadOptions({}, {"no-such-robot", "", {}}, "run.json");
    FAIL() << "no such model";
  } catch (const ModelError& error) {
    EXPECT_EQ(
        std::string(error.what()),
        "run.json: robot.model: 'no-such-robot': no such file, and no built-in model of that name");
  }
  EXPECT_EQ(simulationLoadOptions({}, {}, "run.json").urdfPath, builtinModelUrdf("paper-wmm"));
}

TEST(InitialState, ThePaperRobotStartsAtItsQ0File) {
  const LoadedRobot robot = openRobot({"paper-wmm", "", {}, {}});
  EXPECT_EQ(fs::path(initialStateFile(robot)).filename(), "q0-rest.json");
  const State state = initialState(robot);
  // models/paper-wmm/states/q0-rest.json: q0 = (15°, 90°, −120°, 0, 30°, 0), 1 kg payload.
  const double deg = 3.14159265358979323846 / 180.0;
  const Eigen::VectorXd q0 = (Eigen::VectorXd(6) << 15, 90, -120, 0, 30, 0).finished() * deg;
  EXPECT_LT((state.q - q0).norm(), 1e-15);
  EXPECT_EQ(state.payload.mass, 1.0);
}

TEST_F(AppTest, AModelWithoutAStatesFolderStartsAtRest) {
  const std::string urdf = write("box_arm.urdf", armOnBox());
  RobotRequest request{urdf, "", {}, BasePlateRequest{}};
  const LoadedRobot robot = openRobot(request);
  EXPECT_EQ(initialStateFile(robot), "");
  EXPECT_EQ(initialState(robot).q, Eigen::VectorXd::Zero(2));
}

TEST_F(AppTest, ABasePlateIsSizedFromTheRootsGeometryOrGiven) {
  const std::string urdf = write("box_arm.urdf", armOnBox());
  try {
    (void)openRobot({urdf, "", {}, {}});
    ADD_FAILURE() << "no wheels and no plate";
  } catch (const ModelError& error) {
    EXPECT_EQ(error.kind(), ErrorKind::NoSupportPolygon);
  }
  // Centred under the origin the plate reaches x = ±0.20 and y = ±0.12, at z = −0.05.
  const LoadedRobot automatic = openRobot({urdf, "", {}, BasePlateRequest{}});
  expectPolygon(automatic.model, {{0.20, -0.12}, {0.20, 0.12}, {-0.20, 0.12}, {-0.20, -0.12}});
  EXPECT_LT((automatic.model.platformToM().translation - Vec3(0, 0, -0.05)).norm(), kTolerance);
  const LoadedRobot given = openRobot({urdf, "", {}, BasePlateRequest{0.6, 0.5}});
  expectPolygon(given.model, {{0.3, -0.25}, {0.3, 0.25}, {-0.3, 0.25}, {-0.3, -0.25}});
}

TEST_F(AppTest, AProfileAsksForABasePlate) {
  const std::string urdf = write("box_arm.urdf", armOnBox());
  BasePlate plate = suggestBasePlate({urdf, "", {}, {}});
  plate.width = 0.5;
  write("box_arm.profile.json", plateProfileJson(plate));
  expectPolygon(openRobot({urdf, "", {}, {}}).model,
                {{0.25, -0.12}, {0.25, 0.12}, {-0.25, 0.12}, {-0.25, -0.12}});
  const std::string both =
      write("both.profile.json",
            R"({"base_plate": true, "support_polygon": [[1, 0, 0], [0, 1, 0], [-1, -1, 0]]})");
  try {
    (void)openRobot({urdf, both, {}, {}});
    FAIL() << "a plate and a polygon together";
  } catch (const ModelError& error) {
    EXPECT_EQ(error.file(), both);
    EXPECT_EQ(error.element(), "base_plate");
  }
}

// At q0 the arm leans over the left axis, inside Algorithm 1's band (TOM_2 < TOM_max < TOM_1):
// avoiding, while every other criterion sees it standing.
TEST(Verdicts, ThePaperRobotAtRestStandsByEveryOtherCriterion) {
  const LoadedRobot robot = openRobot({"paper-wmm", "", {}, {}});
  Workspace ws = makeWorkspace(robot.model);
  const Report& report = evaluate(robot.model, robot.parameters, initialState(robot), ws);
  const std::vector<CriterionVerdict> verdicts = criteriaVerdicts(robot.model, report);
  ASSERT_EQ(verdicts.size(), 6u);
  EXPECT_EQ(verdicts[0].criterion, "tom_max");
  EXPECT_EQ(verdicts[0].verdict, "avoiding");
  EXPECT_EQ(verdicts[0].level, VerdictLevel::Caution);
  for (std::size_t i = 1; i < verdicts.size(); ++i)
    EXPECT_EQ(verdicts[i].level, VerdictLevel::Good)
        << verdicts[i].criterion << ": " << verdicts[i].verdict;
}

TEST_F(AppTest, ALiftedWheelAMasslessPlatformAndLostGrip) {
  // The box arm with no <inertial> on its base: the platform has no inertia about any axis.
  std::string urdf = armOnBox();
  const std::size_t from = urdf.find("<inertial>");
  urdf.erase(from, urdf.find("</inertial>", from) + std::string("</inertial>").size() - from);
  const LoadedRobot robot = openRobot({write("massless.urdf", urdf), "", {}, BasePlateRequest{}});
  const Model& model = robot.model;
  ASSERT_TRUE(std::all_of(model.platformInertiaAboutAxes().begin(),
                          model.platformInertiaAboutAxes().end(),
                          [](double i) { return i == 0.0; }));
  Report report;
  report.status = TipOverStatus::Stop;
  report.zmpMargin = -0.01;
  report.forceAngleMeasure = -1.0;
  report.supportForces = {120.0, -3.0, 80.0};
  report.tractionOk = false;
  const std::vector<CriterionVerdict> v = criteriaVerdicts(model, report);
  ASSERT_EQ(v.size(), 6u);
  EXPECT_EQ(v[0].level, VerdictLevel::Bad);
  EXPECT_EQ(v[1].verdict, "outside: tipping");
  EXPECT_EQ(v[2].verdict, "unstable");
  EXPECT_EQ(v[3].criterion, "moment_height");
  EXPECT_EQ(v[3].verdict, "undefined: massless platform");
  EXPECT_EQ(v[3].level, VerdictLevel::Undefined);
  EXPECT_EQ(v[4].verdict, "1 lift(s)");
  EXPECT_EQ(v[5].verdict, "lacking: stop");
  report.status = TipOverStatus::Avoiding;
  EXPECT_EQ(criteriaVerdicts(model, report)[0].level, VerdictLevel::Caution);
}
