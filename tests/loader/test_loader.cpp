// The loader against hand-computed truths: tests/models/small_wmm/small_wmm.urdf is small
// enough to sum by hand (its link poses at q = 0 are written out below), the profiles beside
// it override every key, and every bad input must fail with a message naming file and element.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "support/checks.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover {
namespace {

using test::allNear;
namespace fs = std::filesystem;

constexpr double kTight = 1e-12;
constexpr double kInf = std::numeric_limits<double>::infinity();
const double kQuarterTurn = std::numbers::pi / 2.0;

std::string testModel(const std::string& relative) {
  return std::string(TIPOVER_TEST_MODELS_DIR) + "/" + relative;
}
std::string smallWmm() { return testModel("small_wmm/small_wmm.urdf"); }

LoadedRobot load(const std::string& urdf, const std::string& profile = "") {
  LoadOptions options;
  options.urdfPath = urdf;
  options.profilePath = profile;
  return loadRobot(options);
}

Mat3 rotZ(double angle) { return Eigen::AngleAxisd(angle, Vec3::UnitZ()).toRotationMatrix(); }
Mat3 rotY(double angle) { return Eigen::AngleAxisd(angle, Vec3::UnitY()).toRotationMatrix(); }

// Inertia of a point mass at offset d about the reference point (parallel-axis term).
Mat3 pointMassInertia(double mass, const Vec3& d) {
  return mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
}

// Arm body frames at q = 0 in frame M: [0] the arm root, [i] body i.
std::vector<Pose> armFramesInM(const Model& model) {
  std::vector<Pose> frames{{model.armRootRotation(), model.originR()}};
  for (const ArmJoint& joint : model.joints())
    frames.push_back(frames.back().compose(joint.parentToJoint));
  return frames;
}

struct MassSum {
  double mass = 0.0;
  Vec3 moment = Vec3::Zero();  // Σ m·c
  void add(double m, const Vec3& c) {
    mass += m;
    moment += m * c;
  }
  Vec3 com() const { return moment / mass; }
};

// Total mass and COM at q = 0 in frame M, from the collapsed bodies.
MassSum modelMassInM(const Model& model) {
  MassSum sum;
  const std::vector<Pose> frames = armFramesInM(model);
  sum.add(model.platform().mass, model.platform().com);
  sum.add(model.armRoot().mass, frames[0].apply(model.armRoot().com));
  for (std::size_t i = 0; i < model.armBodies().size(); ++i) {
    sum.add(model.armBodies()[i].mass, frames[i + 1].apply(model.armBodies()[i].com));
  }
  return sum;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

double twiceSignedArea(const std::vector<Vec2>& polygon) {
  double area = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % polygon.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return area;
}

const LinkDescription& describedLink(const LoadedRobot& robot, const std::string& name) {
  for (const LinkDescription& link : robot.description.links) {
    if (link.name == name) return link;
  }
  throw std::runtime_error("no link " + name + " in the description");
}

// A folder of its own under the system's temporary folder, removed afterwards.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '_');  // parameterized tests: "Test/Case"
    path_ = fs::temp_directory_path() /
            ("tipover_test_loader_" + name + "_" + std::to_string(::getpid()));
    fs::create_directories(path_);
  }
  ~TemporaryFolder() { fs::remove_all(path_); }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;

  std::string write(const std::string& name, const std::string& text) const {
    const fs::path file = path_ / name;
    std::ofstream(file) << text;
    return file.string();
  }

 private:
  fs::path path_;
};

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

  ASSERT_EQ(robot.detected.size(), 5u);
  const std::vector<std::string> subjects{"platform:", "wheels:", "arm:", "tool:", "frame M:"};
  for (std::size_t i = 0; i < subjects.size(); ++i) {
    EXPECT_EQ(robot.detected[i].rfind(subjects[i], 0), 0u) << robot.detected[i];
  }
  EXPECT_TRUE(contains(robot.detected[1], "front_left_wheel")) << robot.detected[1];
  EXPECT_TRUE(contains(robot.detected[2], "'joint1', 'joint2', 'joint3'")) << robot.detected[2];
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

// --- profiles ---

TEST(Profile, OverridesEveryKey) {
  const LoadedRobot robot = load(smallWmm(), testModel("small_wmm/two_joint_arm.profile.json"));
  const Model& model = robot.model;
  EXPECT_EQ(robot.profilePath, testModel("small_wmm/two_joint_arm.profile.json"));
  EXPECT_TRUE(robot.detected.empty()) << robot.detected.front();

  // Two arm joints: joint3 is held at zero, so link3 rides on body 2 and is the tool.
  ASSERT_EQ(model.jointCount(), 2);
  EXPECT_EQ(model.toolLink(), "link3");
  const Vec3 link3Com(0.35, 0.0, 0.0);  // link3 origin (0.3, 0, 0) + 0.05 x, in link2's frame
  EXPECT_NEAR(model.armBodies()[1].mass, 1.7, kTight);
  EXPECT_TRUE(
      allNear(Vec3((1.0 * Vec3(0.15, 0, 0) + 0.2 * Vec3(0.1, 0, 0.05) + 0.5 * link3Com) / 1.7),
              model.armBodies()[1].com, kTight));
  EXPECT_TRUE(allNear(Vec3(0.3, 0.0, 0.0), model.toolInLastBody().translation, kTight));

  // Wheels named with a radius of 0.12 m; frame M 0.17 m below base_link, yawed 90°.
  EXPECT_TRUE(allNear(Vec3(0.0, 0.0, -0.17), model.platformToM().translation, kTight));
  EXPECT_TRUE(allNear(rotZ(kQuarterTurn), model.platformToM().rotation, kTight));
  ASSERT_EQ(model.wheels().size(), 4u);
  std::set<std::pair<double, double>> corners;
  for (const Wheel& wheel : model.wheels()) {
    EXPECT_EQ(wheel.radius, 0.12);
    EXPECT_NEAR(wheel.contact.z(), 0.0, kTight);
    corners.insert(
        {std::round(wheel.contact.x() * 1e9) / 1e9, std::round(wheel.contact.y() * 1e9) / 1e9});
  }
  // A base point (x, y) is (y, −x) in M.
  const std::set<std::pair<double, double>> expected{
      {0.25, -0.2}, {-0.25, -0.2}, {0.25, 0.2}, {-0.25, 0.2}};
  EXPECT_EQ(corners, expected);
  EXPECT_GT(twiceSignedArea(model.polygon()), 0.0);
  EXPECT_TRUE(allNear(Vec3(0.0, -0.1, 0.27), model.originR(), kTight));
  EXPECT_TRUE(allNear(Mat3::Identity(), model.armRootRotation(), kTight));

  // Numbers.
  EXPECT_EQ(model.defaultPayload().mass, 2.5);
  EXPECT_TRUE(allNear(Vec3(0.0, 0.0, 0.05), model.defaultPayload().com, 0.0));
  EXPECT_EQ(robot.parameters.margins.tom1, -5.0);
  EXPECT_EQ(robot.parameters.margins.tom2, -300.0);
  EXPECT_TRUE(allNear(std::vector<double>{0.001, 0.002}, robot.parameters.jointGains, 0.0));
  EXPECT_TRUE(allNear(Vec3(0.1, 0.2, 0.3), robot.parameters.platformGains, 0.0));
  EXPECT_TRUE(allNear(Vec3(-0.2, -0.1, -0.5), robot.parameters.platformVelocityMin, 0.0));
  EXPECT_TRUE(allNear(Vec3(0.3, 0.1, 0.5), robot.parameters.platformVelocityMax, 0.0));
  EXPECT_EQ(model.joints()[0].lowerLimit, -1.0);
  EXPECT_EQ(model.joints()[0].upperLimit, 1.0);
  EXPECT_EQ(model.joints()[1].lowerLimit, -0.5);
  EXPECT_EQ(model.joints()[1].upperLimit, 0.7);
  EXPECT_EQ(model.joints()[0].velocityLimit, 1.5);
  EXPECT_EQ(model.joints()[1].velocityLimit, 1.5);
  EXPECT_EQ(model.joints()[0].effortLimit, 50.0);  // not in the profile: the URDF's
  EXPECT_EQ(robot.parameters.terrain.rollingFriction, 0.03);
  EXPECT_EQ(robot.parameters.terrain.tractionCoefficient, 0.8);
}

TEST(Profile, TriangleSupportPolygonCentresFrameM) {
  const LoadedRobot robot = load(smallWmm(), testModel("small_wmm/triangle.profile.json"));
  const Model& model = robot.model;
  // A triangle's area centroid is the mean of its corners.
  const std::vector<Vec3> corners{{0.3, 0.0, -0.15}, {-0.2, 0.25, -0.15}, {-0.2, -0.25, -0.15}};
  const Vec3 centroid = (corners[0] + corners[1] + corners[2]) / 3.0;
  EXPECT_TRUE(allNear(centroid, model.platformToM().translation, kTight));
  ASSERT_EQ(model.polygon().size(), 3u);
  ASSERT_EQ(model.wheels().size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(allNear(Vec2((corners[i] - centroid).head<2>()), model.polygon()[i], kTight));
    EXPECT_EQ(model.wheels()[i].radius, 0.0);
    EXPECT_TRUE(model.wheels()[i].link.empty());
  }
  EXPECT_TRUE(allNear(Vec2::Zero(), model.polygonCentroid(), kTight));
  // Platform, arm, tool and frame M still detected; the wheels not.
  ASSERT_EQ(robot.detected.size(), 4u);
  EXPECT_EQ(robot.detected[0].rfind("platform:", 0), 0u);
  EXPECT_EQ(robot.detected[1].rfind("arm:", 0), 0u);
  EXPECT_EQ(robot.detected[2].rfind("tool:", 0), 0u);
  EXPECT_EQ(robot.detected[3].rfind("frame M:", 0), 0u);
}

TEST(Profile, PentagonKeepsItsOrderAndPerJointValues) {
  const LoadedRobot robot = load(smallWmm(), testModel("small_wmm/pentagon.profile.json"));
  const Model& model = robot.model;
  const std::vector<Vec2> corners{
      {0.3, 0.0}, {0.1, 0.28}, {-0.25, 0.18}, {-0.25, -0.18}, {0.1, -0.28}};
  // Area centroid by a fan of triangles from corner 0: each triangle's centroid weighted by its
  // area.
  double area = 0.0;
  Vec2 weighted = Vec2::Zero();
  for (std::size_t i = 1; i + 1 < corners.size(); ++i) {
    const Vec2 u = corners[i] - corners[0];
    const Vec2 v = corners[i + 1] - corners[0];
    const double triangle = 0.5 * (u.x() * v.y() - u.y() * v.x());
    area += triangle;
    weighted += triangle * (corners[0] + corners[i] + corners[i + 1]) / 3.0;
  }
  const Vec2 centroid = weighted / area;
  EXPECT_TRUE(
      allNear(Vec3(centroid.x(), centroid.y(), -0.15), model.platformToM().translation, kTight));
  ASSERT_EQ(model.polygon().size(), 5u);
  for (std::size_t i = 0; i < 5; ++i)
    EXPECT_TRUE(allNear(Vec2(corners[i] - centroid), model.polygon()[i], kTight));
  EXPECT_TRUE(allNear(std::vector<double>{0.002, 0.002, 0.002}, robot.parameters.jointGains, 0.0));
  EXPECT_EQ(model.joints()[0].velocityLimit, 1.0);
  EXPECT_EQ(model.joints()[1].velocityLimit, 2.0);
  EXPECT_EQ(model.joints()[2].velocityLimit, 0.3);
}

TEST(Profile, BesideTheUrdfIsFoundByName) {
  const std::string urdf = testModel("inertia_warnings/inertia_warnings.urdf");
  const LoadedRobot robot = load(urdf);
  EXPECT_EQ(robot.profilePath, testModel("inertia_warnings/inertia_warnings.profile.json"));
  EXPECT_EQ(robot.model.axisCount(), 4);
}

TEST(Profile, ArmRootThatIsThePlatformLeavesItsMassOnThePlatform) {
  TemporaryFolder folder;
  const std::string profile =
      folder.write("plate.profile.json",
                   R"({"support_polygon": [[0.2, 0, 0], [-0.1, 0.2, 0], [-0.1, -0.2, 0]]})");
  const Model& model = load(testModel("bad/no_wheels.urdf"), profile).model;
  EXPECT_EQ(model.platformLink(), "base_link");
  EXPECT_EQ(model.armRootLink(), "base_link");
  EXPECT_EQ(model.armRoot().mass, 0.0);
  EXPECT_NEAR(model.platform().mass, 3.0, kTight);
  EXPECT_TRUE(allNear(Vec3(0.0, 0.0, 0.1), model.joints()[0].parentToJoint.translation, kTight));
  EXPECT_TRUE(allNear(Vec3(0.0, 0.0, 0.3), model.joints()[1].parentToJoint.translation, kTight));
  EXPECT_EQ(model.toolLink(), "link2");
  EXPECT_EQ(model.armBodies()[1].mass, 0.0);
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
  const LoadedRobot robot = loadRobot({builtinModelUrdf("paper-wmm"), "", {}});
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

// --- errors: one line naming the file and the element ---

struct BadInput {
  std::string name;
  std::string urdf;                // relative to tests/models
  std::string profile;             // JSON text; empty: none
  std::vector<std::string> parts;  // expected in what()
};

void PrintTo(const BadInput& input, std::ostream* out) { *out << input.name; }

class Errors : public ::testing::TestWithParam<BadInput> {};

TEST_P(Errors, NameTheFileAndTheElement) {
  const BadInput& input = GetParam();
  TemporaryFolder folder;
  LoadOptions options;
  options.urdfPath = testModel(input.urdf);
  if (!input.profile.empty())
    options.profilePath = folder.write("robot.profile.json", input.profile);
  try {
    (void)loadRobot(options);
    FAIL() << "loaded without an error";
  } catch (const ModelError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    const std::string expectedFile = input.profile.empty() ? options.urdfPath : options.profilePath;
    EXPECT_EQ(e.file(), expectedFile);
    EXPECT_EQ(message.rfind(expectedFile + ": ", 0), 0u) << message;
    for (const std::string& part : input.parts)
      EXPECT_TRUE(contains(message, part)) << message << "\n  lacks: " << part;
  }
}

const std::string kSmall = "small_wmm/small_wmm.urdf";

INSTANTIATE_TEST_SUITE_P(
    Loader, Errors,
    ::testing::Values(
        BadInput{"MissingUrdf", "no/such/robot.urdf", "", {"cannot open"}},
        BadInput{"MalformedXml", "bad/malformed.urdf", "", {"line 6", "malformed XML"}},
        BadInput{"UnknownParentLink", "bad/unknown_parent.urdf", "", {"no_such_link", "joint1"}},
        BadInput{"NegativeLinkMass", "bad/negative_mass.urdf", "", {"link 'link1'", "negative"}},
        BadInput{
            "NoWheelsNoProfile", "bad/no_wheels.urdf", "", {"wheels:", "no_wheels.profile.json"}},
        BadInput{"UnknownArmJoint",
                 kSmall,
                 R"({"arm_joints": ["joint1", "foo"]})",
                 {"arm_joints[1]: no joint named 'foo' in small_wmm.urdf"}},
        BadInput{"FixedJointInArm",
                 kSmall,
                 R"({"arm_joints": ["joint1", "camera_joint"]})",
                 {"arm_joints[1]", "camera_joint"}},
        BadInput{"ArmJointsOutOfOrder",
                 kSmall,
                 R"({"arm_joints": ["joint2", "joint1"]})",
                 {"arm_joints[1]", "does not hang below"}},
        BadInput{
            "FloatingJointInArm",
            "inertia_warnings/inertia_warnings.urdf",
            R"({"arm_joints": ["tag_joint"], "support_polygon": [[0.2, 0, 0], [-0.1, 0.2, 0], [-0.1, -0.2, 0]]})",
            {"arm_joints[0]", "tag_joint", "not revolute, continuous or prismatic"}},
        BadInput{"UnknownKey",
                 kSmall,
                 R"({"platfrom_link": "base_link"})",
                 {"platfrom_link: unknown key"}},
        BadInput{"UnknownNestedKey",
                 kSmall,
                 R"({"payload": {"mass": 1, "centre": [0, 0, 0]}})",
                 {"payload.centre: unknown key"}},
        BadInput{"WrongType",
                 kSmall,
                 R"({"platform_link": 3})",
                 {"platform_link: expected a string, found number"}},
        BadInput{
            "UnknownLink", kSmall, R"({"tool_link": "hand"})", {"tool_link: no link named 'hand'"}},
        BadInput{
            "ToolNotOnLastJoint", kSmall, R"({"tool_link": "link1"})", {"tool_link", "joint3"}},
        BadInput{"PayloadComLength",
                 kSmall,
                 R"({"payload": {"mass": 1, "com": [0, 0]}})",
                 {"payload.com: expected 3 numbers, found 2"}},
        BadInput{"NegativePayload",
                 kSmall,
                 R"({"payload": {"mass": -1}})",
                 {"payload.mass: must not be negative"}},
        BadInput{
            "HugeNumber", kSmall, R"({"payload": {"mass": 1e999}})", {"payload.mass", "overflow"}},
        BadInput{"HugeNumberInArray",
                 kSmall,
                 R"({"payload": {"com": [0, -1e999, 0]}})",
                 {"payload.com[1]", "overflow"}},
        BadInput{"SyntaxError",
                 kSmall,
                 "{\"margins\": {\"tom1\": -5,}}",
                 {"margins", "parse error at line 1"}},
        BadInput{"MarginsOrder",
                 kSmall,
                 R"({"margins": {"tom1": -600, "tom2": -10}})",
                 {"margins: tom2"}},
        BadInput{"ContactNamesLength",
                 kSmall,
                 R"({"support_polygon": [[0.3, 0, -0.15], [-0.2, 0.25, -0.15], [-0.2, -0.25, -0.15]],
                     "contact_names": ["a", "b"]})",
                 {"contact_names: has 2 names for 3 contacts"}},
        BadInput{"ContactNamesWithoutContacts",
                 kSmall,
                 R"({"contact_names": ["a", "b", "c"]})",
                 {"contact_names: names the contacts"}},
        BadInput{"GainsLength",
                 kSmall,
                 R"({"joint_gains": [0.001, 0.001]})",
                 {"joint_gains: 2 values for 3 arm joints"}},
        BadInput{"ZeroRateLimit",
                 kSmall,
                 R"({"joint_rate_limits": 0})",
                 {"joint_rate_limits: must be positive"}},
        BadInput{"LimitsLength",
                 kSmall,
                 R"({"joint_limits": [[-1, 1]]})",
                 {"joint_limits: 1 entries for 3 arm joints"}},
        BadInput{"TwoWheels",
                 kSmall,
                 R"({"wheels": {"links": ["front_left_wheel", "rear_left_wheel"]}})",
                 {"wheels.links"}},
        BadInput{"WheelWithoutRadius",
                 kSmall,
                 R"({"wheels": {"links": ["battery", "front_left_wheel", "rear_left_wheel"]}})",
                 {"wheels.links[0]", "battery", "wheels.radius"}},
        BadInput{"TooFewPolygonPoints",
                 kSmall,
                 R"({"support_polygon": [[0, 0, 0], [1, 0, 0]]})",
                 {"support_polygon: needs at least 3"}},
        BadInput{
            "NonConvexPolygon",
            kSmall,
            R"({"support_polygon": [[-0.3, -0.3, 0], [0, -0.1, 0], [0.3, -0.3, 0], [0, 0.3, 0]]})",
            {"support_polygon: ", "not strictly convex"}},
        BadInput{
            "ClockwisePolygon",
            kSmall,
            R"({"support_polygon": [[0.3, 0.3, 0], [0.3, -0.3, 0], [-0.3, -0.3, 0], [-0.3, 0.3, 0]]})",
            {"support_polygon: ", "counterclockwise"}},
        BadInput{"PlatformOnTheArm",
                 kSmall,
                 R"({"platform_link": "link2"})",
                 {"platform_link", "joint2"}}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return info.param.name; });

TEST(Errors, MissingProfileNamesTheProfile) {
  LoadOptions options;
  options.urdfPath = smallWmm();
  options.profilePath = testModel("small_wmm/absent.profile.json");
  try {
    (void)loadRobot(options);
    FAIL() << "loaded without an error";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.file(), options.profilePath);
    EXPECT_TRUE(contains(e.what(), "cannot open")) << e.what();
  }
}

}  // namespace
}  // namespace tipover
