// The studio's workspace map (workspaceMapSpec): TOM_max over the tool's x, y at a chosen
// height, for the paper robot from its q0, whose tool starts about 0.6 m above O_R.
#include <gtest/gtest.h>

#include <cmath>

#include "support/paper_robot.hpp"
#include "tipover/app/map_request.hpp"
#include "tipover/app/robot.hpp"
#include "tipover/core/position_ik.hpp"
#include "tipover/io/json_io.hpp"

using namespace tipover;

namespace {

constexpr double kExtent = 0.9;  // m around O_R, as the Map dock's default
constexpr int kCount = 15;

SweepResult runWorkspaceMap(const MapSpec& spec) {
  const Model& model = test_support::paperRobot();
  SweepResult result = makeSweepResult(model.jointCount(), false, 0, cellCount(spec.sweep));
  EXPECT_TRUE(runSweep(model, test_support::paperParameters(), spec.sweep, 1, result, nullptr));
  return result;
}

}  // namespace

class WorkspaceMapHeight : public ::testing::TestWithParam<double> {};

// Every reached cell's joints put the tool (forward kinematics) at the cell's x, y and the
// chosen height (to the IK's 1 µm, and the base state's 1 nm); at each height more than a
// line of cells is reached.
TEST_P(WorkspaceMapHeight, ReachesCellsWithTheToolAtItsTarget) {
  const Model& model = test_support::paperRobot();
  const LoadedRobot robot = openRobot({"paper-wmm", "", {}, {}});
  const double height = GetParam();
  const MapSpec spec = workspaceMapSpec(model, test_support::paperParameters(), "paper-wmm",
                                        initialState(robot), height, 5.0, kExtent, kCount, "map");
  const SweepResult result = runWorkspaceMap(spec);
  PositionIkWorkspace ik(model);
  // The cells' height is the base state's tool height, which is the chosen one.
  const double z = toolPositionInR(model, spec.sweep.base.q, ik).z();
  EXPECT_LT(std::abs(z - height), kHeightTolerance);
  int reached = 0;
  for (long cell = 0; cell < result.count; ++cell) {
    if (result.reached[static_cast<std::size_t>(cell)] == 0) continue;
    ++reached;
    const Vec3 target(spec.sweep.axes[0].values[static_cast<std::size_t>(cell % kCount)],
                      spec.sweep.axes[1].values[static_cast<std::size_t>(cell / kCount)], z);
    const Eigen::VectorXd q = result.q.col(cell);
    EXPECT_LT((toolPositionInR(model, q, ik) - target).norm(), 1e-6) << "cell " << cell;
  }
  EXPECT_GT(reached, kCount) << "at z = " << height << " m";
}

INSTANTIATE_TEST_SUITE_P(PaperRobot, WorkspaceMapHeight, ::testing::Values(0.2, 0.4, 0.7));

TEST(WorkspaceMap, AHeightOutOfReachIsRefusedOnOneLine) {
  const Model& model = test_support::paperRobot();
  const LoadedRobot robot = openRobot({"paper-wmm", "", {}, {}});
  try {
    (void)workspaceMapSpec(model, test_support::paperParameters(), "paper-wmm", initialState(robot),
                           3.0, 5.0, kExtent, kCount, "map");
    FAIL() << "z = 3 m is beyond the arm's reach";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "height");
    EXPECT_EQ(std::string(error.what()), "map: height: the tool cannot reach z = 3 m");
  }
}
