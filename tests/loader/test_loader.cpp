// The loader against hand-computed truths: tests/models/small_wmm/small_wmm.urdf is small
// enough to sum by hand (its link poses at q = 0 are written out below); warnings, mesh paths
// and the built-in models. Profiles: test_profile.cpp; bad input: test_loader_errors.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "loader_test_support.hpp"

namespace tipover::loader_test {
namespace {

using test::allNear;

// --- small_wmm without a profile: everything detected ---

// Link origins and COMs of small_wmm.urdf at q = 0 in base_link's frame, worked out by hand
// from the joint origins (the arm mount yaws by 90°, so an arm link's x runs along base y).
const Vec3 kLidarCom(0.25, 0.0, 0.12);
const Vec3 kBatteryCom(-0.15, 0.0, 0.05);
const Vec3 kBaseCom(0.01, 0.0, 0.0);
const Vec3 kArmBaseOrigin(0.1, 0.0, 0.1);
const Vec3 kArmBaseCom(0.1, 0.0, 0.15);
const Vec3 kLink1Com(0.1, 0.0, 0.3);   // link1 origin (0.1, 0, 0.2) + 0.1 z
const Vec3 kLink2Com(0.1, 0.15, 0.4);  // link2 origin (0.1, 0, 0.4) + 0.15 along its x = base y
const Vec3 kCameraCom(0.1, 0.1, 0.45);
const Vec3 kLink3Com(0.1, 0.35, 0.4);  // link3 origin (0.1, 0.3, 0.4) + 0.05 along base y
const Vec3 kMInBase(0.0, 0.0, -0.15);  // wheel contacts at z = -0.05 - 0.1, centred on x, y

TEST(SmallWmm, DetectsPlatformWheelsArmAndTool) {
  const LoadedRobot robot = load(smallWmm());
  const Model& model = robot.model;
  EXPECT_EQ(model.name(), "small_wmm");
  EXPECT_EQ(model.platformLink(), "base_link");
  EXPECT_EQ(model.armRootLink(), "arm_base_link");
  EXPECT_EQ(model.toolLink(), "tool0");
  ASSERT_EQ(model.jointCount(), 3);
  EXPECT_EQ(model.joints()[0].name, "joint1");
  EXPECT_EQ(model.joints()[1].name, "joint2");
  EXPECT_EQ(model.joints()[2].name, "joint3");
  EXPECT_EQ(model.joints()[2].type, JointType::Prismatic);
  EXPECT_TRUE(robot.profilePath.empty());
  EXPECT_TRUE(robot.warnings.empty()) << robot.warnings.front().message;

  ASSERT_EQ(robot.detected.size(), 6u);
  const std::vector<std::string> subjects{
      "platform:", "contacts:", "drive:", "arm:", "tool:", "frame M:"};
  for (std::size_t i = 0; i < subjects.size(); ++i) {
    EXPECT_EQ(robot.detected[i].rfind(subjects[i], 0), 0u) << robot.detected[i];
  }
  EXPECT_TRUE(contains(robot.detected[1], "front_left_wheel")) << robot.detected[1];
  EXPECT_TRUE(contains(robot.detected[2], "skid_steer")) << robot.detected[2];
  EXPECT_TRUE(contains(robot.detected[3], "'joint1', 'joint2', 'joint3'")) << robot.detected[3];
}

TEST(SmallWmm, TotalMassAndComAreTheSumOverLinks) {
  const Model& model = load(smallWmm()).model;
  MassSum expected;  // in base_link's frame
  expected.add(20.0, kBaseCom);
  for (double x : {0.2, -0.2}) {
    for (double y : {0.25, -0.25}) expected.add(1.0, Vec3(x, y, -0.05));
  }
  expected.add(5.0, kBatteryCom);
  expected.add(0.3, kLidarCom);
  expected.add(2.0, kArmBaseCom);
  expected.add(1.5, kLink1Com);
  expected.add(1.0, kLink2Com);
  expected.add(0.2, kCameraCom);
  expected.add(0.5, kLink3Com);
  ASSERT_NEAR(expected.mass, 34.5, kTight);

  const MassSum actual = modelMassInM(model);
  EXPECT_NEAR(actual.mass, expected.mass, kTight);
  EXPECT_TRUE(allNear(Vec3(expected.com() - kMInBase), actual.com(), kTight));
}

TEST(SmallWmm, CollapsesLinksIntoTheBodiesTheyRideOn) {
  const Model& model = load(smallWmm()).model;

  // Platform: chassis, wheels (spin ignored), battery and the lidar held at zero tilt.
  MassSum platform;
  platform.add(20.0, kBaseCom - kMInBase);
  for (double x : {0.2, -0.2}) {
    for (double y : {0.25, -0.25}) platform.add(1.0, Vec3(x, y, -0.05) - kMInBase);
  }
  platform.add(5.0, kBatteryCom - kMInBase);
  platform.add(0.3, kLidarCom - kMInBase);
  EXPECT_NEAR(model.platform().mass, platform.mass, kTight);
  EXPECT_TRUE(allNear(platform.com(), model.platform().com, kTight));

  // Arm root and the first and last bodies: one link each, in their own frames.
  EXPECT_NEAR(model.armRoot().mass, 2.0, kTight);
  EXPECT_TRUE(allNear(Vec3(0.0, 0.0, 0.05), model.armRoot().com, kTight));
  ASSERT_EQ(model.armBodies().size(), 3u);
  EXPECT_NEAR(model.armBodies()[0].mass, 1.5, kTight);
  EXPECT_TRUE(allNear(Vec3(0.0, 0.0, 0.1), model.armBodies()[0].com, kTight));
  EXPECT_TRUE(allNear(Vec3(0.02, 0.02, 0.005).asDiagonal().toDenseMatrix(),
                      model.armBodies()[0].inertiaAboutCom, kTight));
  EXPECT_NEAR(model.armBodies()[2].mass, 0.5, kTight);
  EXPECT_TRUE(allNear(Vec3(0.05, 0.0, 0.0), model.armBodies()[2].com, kTight));

  // Body 2: link2, whose inertial frame is pitched 90° (diag(0.01, 0.01, 0.001) becomes
  // diag(0.001, 0.01, 0.01) in the link frame), plus the camera fixed to it.
  const Vec3 link2Com(0.15, 0.0, 0.0);
  const Vec3 cameraCom(0.1, 0.0, 0.05);
  const Vec3 com = (1.0 * link2Com + 0.2 * cameraCom) / 1.2;
  const Mat3 inertia = Vec3(0.001, 0.01, 0.01).asDiagonal().toDenseMatrix() +
                       pointMassInertia(1.0, link2Com - com) + 0.0001 * Mat3::Identity() +
                       pointMassInertia(0.2, cameraCom - com);
  EXPECT_NEAR(model.armBodies()[1].mass, 1.2, kTight);
  EXPECT_TRUE(allNear(com, model.armBodies()[1].com, kTight));
  EXPECT_TRUE(allNear(inertia, model.armBodies()[1].inertiaAboutCom, 1e-15));
}

TEST(SmallWmm, JointsCarryTheirOriginsAxesAndLimits) {
  const Model& model = load(smallWmm()).model;
  const std::vector<Vec3> origins{{0.0, 0.0, 0.1}, {0.0, 0.0, 0.2}, {0.3, 0.0, 0.0}};
  const std::vector<Vec3> axes{Vec3::UnitZ(), Vec3::UnitY(),
                               Vec3::UnitX()};  // joint1's "0 0 2" normalized
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE(model.joints()[i].name);
    EXPECT_TRUE(allNear(origins[i], model.joints()[i].parentToJoint.translation, kTight));
    EXPECT_TRUE(allNear(Mat3::Identity(), model.joints()[i].parentToJoint.rotation, kTight));
    EXPECT_TRUE(allNear(axes[i], model.joints()[i].axis, kTight));
  }
  EXPECT_EQ(model.joints()[0].lowerLimit, -3.0);
  EXPECT_EQ(model.joints()[0].upperLimit, 3.0);
  EXPECT_EQ(model.joints()[0].velocityLimit, 2.0);
  EXPECT_EQ(model.joints()[0].effortLimit, 50.0);
  EXPECT_EQ(model.joints()[1].lowerLimit, -1.5);
  EXPECT_EQ(model.joints()[1].upperLimit, 1.5);
  EXPECT_EQ(model.joints()[1].velocityLimit, kInf);  // velocity="0": unspecified
  EXPECT_EQ(model.joints()[1].effortLimit, kInf);
  EXPECT_EQ(model.joints()[2].lowerLimit, 0.0);
  EXPECT_EQ(model.joints()[2].upperLimit, 0.1);
  EXPECT_EQ(model.joints()[2].velocityLimit, 0.5);
}

TEST(SmallWmm, FrameMSitsOnTheGroundBetweenTheWheels) {
  const Model& model = load(smallWmm()).model;
  EXPECT_TRUE(allNear(kMInBase, model.platformToM().translation, kTight));
  EXPECT_TRUE(allNear(Mat3::Identity(), model.platformToM().rotation, kTight));
  EXPECT_TRUE(allNear(Vec3(kArmBaseOrigin - kMInBase), model.originR(), kTight));
  EXPECT_TRUE(allNear(rotZ(kQuarterTurn), model.armRootRotation(), kTight));

  // Four contacts 0.1 m (the wheel radius) below the wheel centres, counterclockwise.
  ASSERT_EQ(model.polygon().size(), 4u);
  ASSERT_EQ(model.wheels().size(), 4u);
  EXPECT_NEAR(twiceSignedArea(model.polygon()), 2.0 * 0.4 * 0.5, kTight);
  std::set<std::pair<double, double>> corners;
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(model.wheels()[i].radius, 0.1);
    EXPECT_NEAR(model.wheels()[i].contact.z(), 0.0, kTight);
    EXPECT_TRUE(allNear(model.wheels()[i].contact.head<2>(), model.polygon()[i], kTight));
    corners.insert({std::round(model.polygon()[i].x() * 1e9) / 1e9,
                    std::round(model.polygon()[i].y() * 1e9) / 1e9});
  }
  const std::set<std::pair<double, double>> expected{
      {0.2, 0.25}, {0.2, -0.25}, {-0.2, 0.25}, {-0.2, -0.25}};
  EXPECT_EQ(corners, expected);
  EXPECT_TRUE(allNear(Vec2::Zero(), model.polygonCentroid(), kTight));
}

TEST(SmallWmm, ToolPoseInTheLastBody) {
  const Model& model = load(smallWmm()).model;
  EXPECT_TRUE(allNear(Vec3(0.1, 0.0, 0.0), model.toolInLastBody().translation, kTight));
  EXPECT_TRUE(allNear(rotY(kQuarterTurn), model.toolInLastBody().rotation, kTight));
}

TEST(SmallWmm, DescriptionPlacesEveryLinkOnItsBody) {
  const LoadedRobot robot = load(smallWmm());
  EXPECT_EQ(robot.description.links.size(), 14u);
  const LinkDescription& base = describedLink(robot, "base_link");
  EXPECT_EQ(base.body, -1);
  EXPECT_TRUE(allNear(Vec3(-kMInBase), base.poseInBody.translation, kTight));
  ASSERT_EQ(base.visuals.size(), 1u);
  EXPECT_EQ(base.visuals[0].kind, VisualGeometry::Kind::Box);
  EXPECT_TRUE(allNear(Vec3(0.6, 0.4, 0.2), base.visuals[0].size, kTight));
  EXPECT_TRUE(
      allNear(Eigen::Vector4d(0, 0, 1, 1), base.visuals[0].rgba, kTight));  // named material "blue"

  const LinkDescription& wheel = describedLink(robot, "front_left_wheel");
  EXPECT_EQ(wheel.body, -1);
  ASSERT_EQ(wheel.visuals.size(), 1u);
  EXPECT_EQ(wheel.visuals[0].kind, VisualGeometry::Kind::Cylinder);
  EXPECT_EQ(wheel.visuals[0].radius, 0.1);
  EXPECT_EQ(wheel.visuals[0].length, 0.05);
  EXPECT_EQ(describedLink(robot, "rear_right_wheel").visuals[0].kind, VisualGeometry::Kind::Sphere);

  EXPECT_EQ(describedLink(robot, "arm_base_link").body, 0);
  EXPECT_EQ(describedLink(robot, "link1").body, 1);
  const LinkDescription& camera = describedLink(robot, "camera");
  EXPECT_EQ(camera.body, 2);
  EXPECT_TRUE(allNear(Vec3(0.1, 0.0, 0.05), camera.poseInBody.translation, kTight));
  EXPECT_EQ(describedLink(robot, "tool0").body, 3);
  EXPECT_EQ(describedLink(robot, "lidar").body, -1);
}

// --- warnings ---

TEST(Warnings, SuspiciousInertiasFloatingJointsAndMissingMeshesLoad) {
  const LoadedRobot robot = load(testModel("inertia_warnings/inertia_warnings.urdf"));
  auto count = [&](const std::string& element, const std::string& message) {
    int n = 0;
    for (const LoadWarning& w : robot.warnings)
      n += w.element == element && contains(w.message, message) ? 1 : 0;
    return n;
  };
  EXPECT_EQ(count("link 'link1'", "triangle inequality"), 1);
  EXPECT_EQ(count("link 'link2'", "not positive-definite"), 1);
  EXPECT_EQ(count("joint 'tag_joint'", "floating"), 1);
  EXPECT_EQ(count("link 'base_link'", "mesh 'missing/base.stl' not found"),
            1);  // used twice, said once
  EXPECT_EQ(robot.warnings.size(), 4u);
  for (const LoadWarning& w : robot.warnings)
    EXPECT_EQ(w.file, testModel("inertia_warnings/inertia_warnings.urdf"));

  // The floating link rides on the platform as if fixed.
  EXPECT_NEAR(robot.model.platform().mass, 0.5, kTight);
  // Visuals: named and inline materials, scale, nothing resolved for a missing mesh.
  const LinkDescription& base = describedLink(robot, "base_link");
  ASSERT_EQ(base.visuals.size(), 2u);
  EXPECT_TRUE(allNear(Eigen::Vector4d(1, 0, 0, 1), base.visuals[0].rgba, kTight));
  EXPECT_TRUE(allNear(Eigen::Vector4d(0, 1, 0, 0.5), base.visuals[1].rgba, kTight));
  EXPECT_TRUE(allNear(Vec3(2, 2, 2), base.visuals[1].meshScale, 0.0));
  EXPECT_EQ(base.visuals[0].meshUri, "missing/base.stl");
  EXPECT_TRUE(base.visuals[0].meshPath.empty());
  // The continuous joint1 is an arm joint without limits.
  EXPECT_EQ(robot.model.joints()[0].lowerLimit, -kInf);
  EXPECT_EQ(robot.model.joints()[0].upperLimit, kInf);
}

// --- mesh paths ---

int missingMeshWarnings(const LoadedRobot& robot) {
  int n = 0;
  for (const LoadWarning& w : robot.warnings) n += contains(w.message, "not found") ? 1 : 0;
  return n;
}

TEST(MeshPaths, PackageUrisSearchTheUrdfsAncestorsAndGivenRoots) {
  const std::string urdf = testModel("meshes/pkg_a/urdf/meshes.urdf");
  const std::string part =
      fs::path(testModel("meshes/pkg_a/meshes/part.stl")).lexically_normal().string();
  const std::string other =
      fs::path(testModel("meshes/other_root/pkg_b/meshes/other.stl")).lexically_normal().string();

  const LoadedRobot alone = load(urdf);
  const std::vector<VisualGeometry>& visuals = describedLink(alone, "base_link").visuals;
  ASSERT_EQ(visuals.size(), 4u);
  EXPECT_EQ(visuals[0].meshPath, part);  // package://pkg_a/ beside the URDF
  EXPECT_EQ(visuals[1].meshPath, part);  // relative to the URDF's folder
  EXPECT_TRUE(visuals[2].meshPath.empty());
  EXPECT_TRUE(visuals[3].meshPath.empty());
  EXPECT_EQ(missingMeshWarnings(alone), 2);  // pkg_b and pkg_c, each once

  LoadOptions options;
  options.urdfPath = urdf;
  options.packagePaths = {testModel("meshes/other_root")};
  const LoadedRobot withRoot = loadRobot(options);
  EXPECT_EQ(describedLink(withRoot, "base_link").visuals[2].meshPath, other);
  EXPECT_EQ(missingMeshWarnings(withRoot), 1);
}

TEST(MeshPaths, RosPackagePathIsSearched) {
  const char* previous = std::getenv("ROS_PACKAGE_PATH");
  const std::string saved = previous ? previous : "";
  ::setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + testModel("meshes/other_root")).c_str(), 1);
  const LoadedRobot robot = load(testModel("meshes/pkg_a/urdf/meshes.urdf"));
  if (previous) {
    ::setenv("ROS_PACKAGE_PATH", saved.c_str(), 1);
  } else {
    ::unsetenv("ROS_PACKAGE_PATH");
  }
  EXPECT_FALSE(describedLink(robot, "base_link").visuals[2].meshPath.empty());
  EXPECT_EQ(missingMeshWarnings(robot), 1);
}

TEST(MeshPaths, FileUris) {
  TemporaryFolder folder;
  const std::string part =
      fs::path(testModel("meshes/pkg_a/meshes/part.stl")).lexically_normal().string();
  const std::string urdf = folder.write("file_uris.urdf", R"(<robot name="file_uris">
    <link name="base_link">
      <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
      <visual><geometry><mesh filename="file://)" + part + R"("/></geometry></visual>
      <visual><geometry><mesh filename="file:///nonexistent/part.stl"/></geometry></visual>
    </link>
    <link name="link1"/>
    <joint name="joint1" type="continuous">
      <parent link="base_link"/><child link="link1"/><axis xyz="0 0 1"/>
    </joint>
  </robot>)");
  const std::string profile = folder.write(
      "plate.json", R"({"support_polygon": [[0.2, 0, 0], [-0.1, 0.2, 0], [-0.1, -0.2, 0]]})");
  const LoadedRobot robot = load(urdf, profile);
  const std::vector<VisualGeometry>& visuals = describedLink(robot, "base_link").visuals;
  ASSERT_EQ(visuals.size(), 2u);
  EXPECT_EQ(visuals[0].meshPath, part);
  EXPECT_TRUE(visuals[1].meshPath.empty());
  EXPECT_EQ(missingMeshWarnings(robot), 1);
}

// --- built-in models ---

// The paper's wheels are numbered 1, 2 (front), 3, 4 (rear) and its tip-over axes go
// 1 → 2 → 4 → 3 counterclockwise: the profile's contact names make the axes read as its.
TEST(BuiltinModels, PaperRobotNamesItsAxesAsThePaper) {
  const LoadedRobot robot = loadRobot({builtinModelUrdf("paper-wmm"), "", {}, {}});
  const Model& model = robot.model;
  ASSERT_EQ(model.axisCount(), 4);
  EXPECT_EQ(model.axisName(0), "TOA12");
  EXPECT_EQ(model.axisName(1), "TOA24");
  EXPECT_EQ(model.axisName(2), "TOA43");
  EXPECT_EQ(model.axisName(3), "TOA31");
  // TOA12 is the front axis: both of its contacts at x = +L/2.
  EXPECT_DOUBLE_EQ(model.polygon()[0].x(), 0.255);
  EXPECT_DOUBLE_EQ(model.polygon()[1].x(), 0.255);
}

TEST(BuiltinModels, FoundByFolderName) {
  const std::string paper = std::string(TIPOVER_SOURCE_MODELS_DIR) + "/paper-wmm/paper-wmm.urdf";
  ASSERT_TRUE(fs::exists(paper)) << "the in-repo paper robot is missing: " << paper;
  ::unsetenv("TIPOVER_MODELS_DIR");
  EXPECT_EQ(builtinModelUrdf("paper-wmm"), fs::path(paper).lexically_normal().string());
}

TEST(BuiltinModels, EnvironmentFolderComesFirst) {
  ::setenv("TIPOVER_MODELS_DIR", TIPOVER_TEST_MODELS_DIR, 1);
  EXPECT_EQ(builtinModelUrdf("small_wmm"), fs::path(smallWmm()).lexically_normal().string());
  ::unsetenv("TIPOVER_MODELS_DIR");
}

TEST(BuiltinModels, UnknownNamesAndPathsGiveNothing) {
  EXPECT_EQ(builtinModelUrdf("no-such-robot"), "");
  EXPECT_EQ(builtinModelUrdf(""), "");
  EXPECT_EQ(builtinModelUrdf("../models/paper-wmm"), "");
}
}  // namespace
}  // namespace tipover::loader_test
