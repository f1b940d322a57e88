// Third-party URDFs from ../shared/models load, and their total mass and COM at q = 0 equal
// a sum over the URDF's <inertial> elements computed here with urdfdom's own types and a
// forward kinematics of a few lines, independent of the loader's collapse.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "loader_test_support.hpp"
#include "support/checks.hpp"
#include "support/plan_checks.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover {
namespace {

using test::allNear;
namespace fs = std::filesystem;

struct SharedModel {
  std::string name;
  std::string urdf;     // relative to the shared models folder
  std::string profile;  // relative to tests/models; empty: detected
  bool local = false;   // urdf relative to tests/models (the project's own test robots)
};

void PrintTo(const SharedModel& model, std::ostream* out) { *out << model.name; }

std::string sharedModelsDir() { return TIPOVER_SHARED_MODELS_DIR; }

// A link frame in the URDF root frame, urdfdom types only.
struct Frame {
  urdf::Rotation rotation;
  urdf::Vector3 position;
  urdf::Vector3 apply(const urdf::Vector3& p) const { return rotation * p + position; }
  Frame then(const urdf::Pose& child) const {
    return {rotation * child.rotation, apply(child.position)};
  }
};

Vec3 toVec3(const urdf::Vector3& v) { return Vec3(v.x, v.y, v.z); }

Mat3 toMat3(const urdf::Rotation& r) {
  double x = 0, y = 0, z = 0, w = 1;
  r.getQuaternion(x, y, z, w);
  return Eigen::Quaterniond(w, x, y, z).toRotationMatrix();
}

// Inertia of a point mass at offset d about the reference point (parallel-axis term).
Mat3 pointMassInertia(double mass, const Vec3& d) {
  return mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
}

// Every link's frame at q = 0 (all joints at their zero position).
std::map<std::string, Frame> linkFrames(const urdf::ModelInterface& model) {
  std::map<std::string, Frame> frames;
  std::vector<urdf::LinkConstSharedPtr> pending{model.getRoot()};
  frames[model.getRoot()->name] = Frame{};
  while (!pending.empty()) {
    const urdf::LinkConstSharedPtr link = pending.back();
    pending.pop_back();
    for (const auto& joint : link->child_joints) {
      frames[joint->child_link_name] =
          frames[link->name].then(joint->parent_to_joint_origin_transform);
      pending.push_back(model.getLink(joint->child_link_name));
    }
  }
  return frames;
}

class SharedModels : public ::testing::TestWithParam<SharedModel> {
 protected:
  void SetUp() override {
    if (!GetParam().local && !fs::is_directory(sharedModelsDir())) {
      GTEST_SKIP() << "no shared models folder at " << sharedModelsDir()
                   << " (../shared/models beside the checkout)";
    }
    urdfPath_ = (GetParam().local ? std::string(TIPOVER_TEST_MODELS_DIR) : sharedModelsDir()) +
                "/" + GetParam().urdf;
    if (!fs::exists(urdfPath_)) GTEST_SKIP() << urdfPath_ << " is absent";
    LoadOptions options;
    options.urdfPath = urdfPath_;
    if (!GetParam().profile.empty())
      options.profilePath = std::string(TIPOVER_TEST_MODELS_DIR) + "/" + GetParam().profile;
    robot_.emplace(loadRobot(options));
    std::string warnings;
    for (const LoadWarning& w : robot_->warnings) warnings += w.element + ": " + w.message + "; ";
    RecordProperty("warnings", warnings);
  }

  std::string urdfPath_;
  std::optional<LoadedRobot> robot_;  // loaded in SetUp
};

TEST_P(SharedModels, MassComAndInertiaEqualTheSumOverInertials) {
  // Truth: Σ m and Σ m·c over the URDF's inertials, c placed by the links' frames at q = 0.
  const urdf::ModelInterfaceSharedPtr urdfModel = urdf::parseURDFFile(urdfPath_);
  ASSERT_TRUE(urdfModel);
  const std::map<std::string, Frame> frames = linkFrames(*urdfModel);
  double mass = 0.0;
  Vec3 moment = Vec3::Zero();
  for (const auto& [name, link] : urdfModel->links_) {
    if (!link->inertial) continue;
    mass += link->inertial->mass;
    moment += link->inertial->mass * toVec3(frames.at(name).apply(link->inertial->origin.position));
  }

  // The model: every body at q = 0, brought into the URDF root frame through frame M.
  const Model& model = robot_->model;
  const Frame& platform = frames.at(model.platformLink());
  auto inRoot = [&](const Vec3& pInPlatform) {
    return toVec3(platform.apply(urdf::Vector3(pInPlatform.x(), pInPlatform.y(), pInPlatform.z())));
  };
  // Tree joint k (state joints, then mimics) hangs from body parent(k) + 1, in M.
  std::vector<Pose> bodies{{model.armRootRotation(), model.originR()}};
  for (int k = 0; k < model.treeJointCount(); ++k) {
    const ArmJoint& joint =
        k < model.jointCount() ? model.joints()[k] : model.mimics()[k - model.jointCount()].joint;
    bodies.push_back(bodies[model.parent(k) + 1].compose(joint.parentToJoint));
  }
  double modelMass = model.platform().mass + model.armRoot().mass;
  Vec3 modelMoment =
      model.platform().mass * inRoot(model.platformToM().apply(model.platform().com)) +
      model.armRoot().mass *
          inRoot(model.platformToM().apply(bodies[0].apply(model.armRoot().com)));
  for (std::size_t i = 0; i < model.armBodies().size(); ++i) {
    const RigidBodyInertia& body = model.armBodies()[i];
    modelMass += body.mass;
    modelMoment += body.mass * inRoot(model.platformToM().apply(bodies[i + 1].apply(body.com)));
  }

  ASSERT_GT(mass, 0.0);
  EXPECT_NEAR(modelMass, mass, 1e-12 * mass);
  const Vec3 com = moment / mass;
  EXPECT_TRUE(allNear(com, Vec3(modelMoment / modelMass), 1e-12));

  // Rotational inertia about that COM, in the root frame: each inertial's tensor turned by
  // its link frame and its <origin> rpy, plus its parallel-axis term.
  Mat3 inertia = Mat3::Zero();
  for (const auto& [name, link] : urdfModel->links_) {
    if (!link->inertial) continue;
    const urdf::Inertial& in = *link->inertial;
    Mat3 principal;
    principal << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Mat3 rotation = toMat3(frames.at(name).rotation * in.origin.rotation);
    const Vec3 c = toVec3(frames.at(name).apply(in.origin.position));
    inertia += rotation * principal * rotation.transpose() + pointMassInertia(in.mass, c - com);
  }
  const Mat3 platformRotation = toMat3(platform.rotation) * model.platformToM().rotation;
  auto bodyInertia = [&](const RigidBodyInertia& body, const Mat3& rotationInM,
                         const Vec3& comInM) {
    const Mat3 rotation = platformRotation * rotationInM;
    const Vec3 c = inRoot(model.platformToM().apply(comInM));
    return Mat3(rotation * body.inertiaAboutCom * rotation.transpose() +
                pointMassInertia(body.mass, c - com));
  };
  Mat3 modelInertia =
      bodyInertia(model.platform(), Mat3::Identity(), model.platform().com) +
      bodyInertia(model.armRoot(), bodies[0].rotation, bodies[0].apply(model.armRoot().com));
  for (std::size_t i = 0; i < model.armBodies().size(); ++i) {
    const RigidBodyInertia& body = model.armBodies()[i];
    modelInertia += bodyInertia(body, bodies[i + 1].rotation, bodies[i + 1].apply(body.com));
  }
  EXPECT_TRUE(allNear(inertia, modelInertia, 1e-12 * inertia.norm()));
}

TEST_P(SharedModels, EveryMeshResolves) {
  int meshes = 0;
  for (const LinkDescription& link : robot_->description.links) {
    for (const VisualGeometry& visual : link.visuals) {
      if (visual.kind != VisualGeometry::Kind::Mesh) continue;
      ++meshes;
      EXPECT_FALSE(visual.meshPath.empty()) << link.name << ": " << visual.meshUri;
      EXPECT_TRUE(fs::is_regular_file(visual.meshPath)) << visual.meshPath;
    }
  }
  if (!GetParam().local) {
    EXPECT_GT(meshes, 0);
  }
  for (const LoadWarning& w : robot_->warnings)
    EXPECT_FALSE(w.message.find("not found") != std::string::npos) << w.message;
}

// Issue 9: on 1,000 random moving states (slopes, payloads, tool wrenches) inside the trigger
// band, every suggestion's state one period on gives its predicted σ and TOM_max when
// evaluated afresh, and TOM_max is never above holding the command (support/plan_checks.hpp).
TEST_P(SharedModels, SuggestionsPredictTheirStateAndAreNeverWorseThanNothing) {
  test::Rng rng(2026);
  test::checkPlans(robot_->model, robot_->parameters, rng);
}

// TOM against the independent d'Alembert sum of tests/support/reference at 1e-9 relative, on
// 1,000 random moving states (payloads and tool wrenches at every tool) of each robot.
TEST_P(SharedModels, TomEqualsTheIndependentReferenceOnRandomMovingStates) {
  loader_test::expectTomEqualsTheReference(robot_->model, 2027, 1000);
}

INSTANTIATE_TEST_SUITE_P(
    Loader, SharedModels,
    ::testing::Values(
        SharedModel{"husky_ur5", "husky_ur5/husky_description/urdf/husky_ur5.urdf", ""},
        SharedModel{"staubli_tx60", "staubli_tx60/staubli_tx60_support/urdf/tx60.urdf",
                    "shared/tx60.profile.json"},
        SharedModel{"ur5", "ur5_ur10/ur_description/urdf/ur5.urdf", "shared/ur5.profile.json"},
        SharedModel{"ur10", "ur5_ur10/ur_description/urdf/ur10.urdf", "shared/ur10.profile.json"},
        SharedModel{"panda", "panda/example-robot-data/robots/panda_description/urdf/panda.urdf",
                    "shared/panda.profile.json"}),
    [](const ::testing::TestParamInfo<SharedModel>& info) { return info.param.name; });

// The project's own mobile bases (tests/models/mobile_bases), detected without a profile.
INSTANTIATE_TEST_SUITE_P(
    MobileBases, SharedModels,
    ::testing::Values(SharedModel{"diff_casters", "mobile_bases/diff_casters.urdf", "", true},
                      SharedModel{"mesh_base", "mobile_bases/mesh_base.urdf", "", true},
                      SharedModel{"skid_six", "mobile_bases/skid_six.urdf", "", true},
                      SharedModel{"omni_base", "mobile_bases/omni_base.urdf", "", true},
                      SharedModel{"mecanum_base", "mobile_bases/mecanum_base.urdf", "", true},
                      SharedModel{"ackermann_base", "mobile_bases/ackermann_base.urdf", "", true},
                      SharedModel{"dual_arm", "trees/dual_arm.urdf", "", true}),
    [](const ::testing::TestParamInfo<SharedModel>& info) { return info.param.name; });

// The dual-arm robot's platform is one rigid body: its massless base_footprint root, the
// chassis on base_link that the torso hangs from, and everything riding on them (wheels and
// swivel casters on continuous joints), i.e. every link reached from the root without crossing
// a revolute or prismatic joint, summed here with urdfdom; the moment-height measure is defined.
TEST(DualArmPlatform, IsTheBaseLinkAndEverythingRidingOnIt) {
  const std::string urdf = std::string(TIPOVER_TEST_MODELS_DIR) + "/trees/dual_arm.urdf";
  const urdf::ModelInterfaceSharedPtr urdfModel = urdf::parseURDFFile(urdf);
  ASSERT_TRUE(urdfModel);
  const std::map<std::string, Frame> frames = linkFrames(*urdfModel);
  double mass = 0.0;
  Vec3 moment = Vec3::Zero();
  std::vector<urdf::LinkConstSharedPtr> pending{urdfModel->getRoot()};
  while (!pending.empty()) {
    const urdf::LinkConstSharedPtr link = pending.back();
    pending.pop_back();
    if (link->inertial) {
      mass += link->inertial->mass;
      moment += link->inertial->mass *
                toVec3(frames.at(link->name).apply(link->inertial->origin.position));
    }
    for (const auto& joint : link->child_joints) {
      if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::PRISMATIC)
        pending.push_back(urdfModel->getLink(joint->child_link_name));
    }
  }
  ASSERT_GT(mass, 45.0);  // the chassis and more

  LoadOptions options;
  options.urdfPath = urdf;
  const LoadedRobot robot = loadRobot(options);
  const Model& model = robot.model;
  EXPECT_EQ(model.joints().front().name, "torso_lift_joint");
  EXPECT_NEAR(model.platform().mass, mass, 1e-12 * mass);
  EXPECT_EQ(model.armRoot().mass, 0.0);
  const Vec3 com = model.platformToM().apply(model.platform().com);
  const Frame& platform = frames.at(model.platformLink());
  EXPECT_TRUE(allNear(toVec3(platform.apply(urdf::Vector3(com.x(), com.y(), com.z()))),
                      Vec3(moment / mass), 1e-12));

  Workspace ws = makeWorkspace(model);
  const Report& report = evaluate(model, robot.parameters, makeState(model), ws);
  EXPECT_TRUE(std::isfinite(report.momentHeightMeasure));
  EXPECT_GT(report.momentHeightMeasure, 0.0);
}

// The Husky without a profile: wheels, arm and polygon found from the URDF alone.
TEST(HuskyUr5, DetectsWheelsArmAndSupportPolygon) {
  const std::string urdf = sharedModelsDir() + "/husky_ur5/husky_description/urdf/husky_ur5.urdf";
  if (!fs::exists(urdf)) GTEST_SKIP() << "no " << urdf << " (../shared/models beside the checkout)";
  LoadOptions options;
  options.urdfPath = urdf;
  const LoadedRobot robot = loadRobot(options);
  const Model& model = robot.model;
  EXPECT_TRUE(robot.profilePath.empty());
  EXPECT_EQ(model.platformLink(), "base_link");
  EXPECT_EQ(model.armRootLink(), "ur5_arm_base_link");
  ASSERT_EQ(model.jointCount(), 6);
  EXPECT_EQ(model.joints().front().name, "ur5_arm_shoulder_pan_joint");
  EXPECT_EQ(model.joints().back().name, "ur5_arm_wrist_3_joint");

  // Truth from the URDF: wheel joint origins and the collision cylinders' radius.
  const urdf::ModelInterfaceSharedPtr urdfModel = urdf::parseURDFFile(urdf);
  ASSERT_TRUE(urdfModel);
  std::vector<Vec3> contacts;
  for (const char* wheel :
       {"front_left_wheel", "front_right_wheel", "rear_left_wheel", "rear_right_wheel"}) {
    const auto joint = urdfModel->getJoint(wheel);
    const auto link = urdfModel->getLink(joint->child_link_name);
    const auto* cylinder = dynamic_cast<const urdf::Cylinder*>(link->collision->geometry.get());
    ASSERT_NE(cylinder, nullptr) << wheel;
    contacts.push_back(toVec3(joint->parent_to_joint_origin_transform.position) -
                       cylinder->radius * Vec3::UnitZ());
  }
  Vec3 centre = Vec3::Zero();
  for (const Vec3& c : contacts) centre += c / 4.0;  // a rectangle's centroid is its corners' mean

  EXPECT_TRUE(allNear(centre, model.platformToM().translation, 1e-12));
  ASSERT_EQ(model.polygon().size(), 4u);
  for (const Vec3& c : contacts) {
    bool found = false;
    for (const Vec2& vertex : model.polygon())
      found = found || (vertex - (c - centre).head<2>()).norm() < 1e-12;
    EXPECT_TRUE(found) << "no polygon vertex at " << (c - centre).transpose();
  }
  double twiceArea = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec2& a = model.polygon()[i];
    const Vec2& b = model.polygon()[(i + 1) % 4];
    twiceArea += a.x() * b.y() - b.x() * a.y();
  }
  EXPECT_GT(twiceArea, 0.0);  // counterclockwise
}

}  // namespace
}  // namespace tipover
