// The project's own mobile bases (tests/models/mobile_bases), loaded without a profile: the
// contacts found from the collision geometry against the hand-computed ones (in each URDF's
// comment), the support polygon as their counterclockwise hull, the drive type, where each
// contact came from, and TOM against the independent d'Alembert reference on random moving
// states. Mass and COM are checked against urdfdom's sums in test_shared_models.
#include "loader_test_support.hpp"
#include "support/random_model.hpp"
#include "support/reference.hpp"
#include "tipover/core/evaluate.hpp"

namespace tipover::loader_test {
namespace {

struct MobileBase {
  std::string name;
  DriveType drive;
  std::vector<Vec3> contacts;        // every ground point, base_footprint (or base_link) frame
  std::vector<Vec3> corners;         // the polygon's corners, counterclockwise from any of them
  std::vector<std::string> sources;  // words the detected sentence must hold
};

void PrintTo(const MobileBase& base, std::ostream* out) { *out << base.name; }

std::vector<MobileBase> bases() {
  const double c = 0.22 * std::cos(2.0 * std::numbers::pi / 3.0);
  const double s = 0.22 * std::sin(2.0 * std::numbers::pi / 3.0);
  return {
      {"diff_casters",
       DriveType::Differential,
       {{0, 0.23, 0}, {0, -0.23, 0}, {-0.25, 0, 0}, {0.22, 0, 0}},
       {{0.22, 0, 0}, {0, 0.23, 0}, {-0.25, 0, 0}, {0, -0.23, 0}},
       {"wheel on continuous joint 'left_wheel_joint'",
        "'rear_caster' at (-0.25, 0, 0) (fixed to the platform, sphere)",
        "below swivel 'front_caster_swivel', at its current offset"}},
      {"mesh_base",
       DriveType::Differential,
       {{0, 0.22, 0}, {0, 0.18, 0}, {0, -0.18, 0}, {0, -0.22, 0}, {0.25, 0, 0}, {-0.25, 0, 0}},
       {{0.25, 0, 0}, {0, 0.22, 0}, {-0.25, 0, 0}, {0, -0.22, 0}},
       {"wheel on continuous joint 'right_wheel_joint', mesh",
        "'base_link' at (0.25, 0, 0) (fixed to the platform, mesh)"}},
      {"skid_six",
       DriveType::SkidSteer,
       {{0.3, 0.3, 0}, {0.3, -0.3, 0}, {0, 0.3, 0}, {0, -0.3, 0}, {-0.3, 0.3, 0}, {-0.3, -0.3, 0}},
       {{0.3, -0.3, 0}, {0.3, 0.3, 0}, {-0.3, 0.3, 0}, {-0.3, -0.3, 0}},
       {"wheel on continuous joint 'left_wheel_2_joint', cylinder"}},
      {"omni_base",
       DriveType::Omnidirectional,
       {{0.22, 0, 0}, {c, s, 0}, {c, -s, 0}},
       {{0.22, 0, 0}, {c, s, 0}, {c, -s, 0}},
       {"wheel on continuous joint 'omni_wheel_3_joint'"}},
      {"mecanum_base",
       DriveType::Omnidirectional,
       {{0.25, 0.2, 0}, {0.25, -0.2, 0}, {-0.25, 0.2, 0}, {-0.25, -0.2, 0}},
       {{0.25, -0.2, 0}, {0.25, 0.2, 0}, {-0.25, 0.2, 0}, {-0.25, -0.2, 0}},
       {"wheel on continuous joint 'front_left_mecanum_wheel_joint'"}},
      {"ackermann_base",
       DriveType::Ackermann,
       {{0.3, 0.25, 0}, {0.3, -0.25, 0}, {-0.3, 0.25, 0}, {-0.3, -0.25, 0}},
       {{0.3, -0.25, 0}, {0.3, 0.25, 0}, {-0.3, 0.25, 0}, {-0.3, -0.25, 0}},
       {"wheel on continuous joint 'rear_left_wheel_joint'"}},
  };
}

class MobileBases : public ::testing::TestWithParam<MobileBase> {
 protected:
  LoadedRobot robot_ = load(testModel("mobile_bases/" + GetParam().name + ".urdf"));
};

// Frame M's origin is the polygon's area centroid on the ground (z = 0 for these bases).
Vec3 inPlatformFrame(const Model& model, const Vec3& inM) { return model.platformToM().apply(inM); }

// Mesh files hold float32 vertices (STL always): 6e-8 relative on 0.25 m, so 1e-7 m.
constexpr double kContactTolerance = 1e-7;

TEST_P(MobileBases, ContactsAreTheHandComputedOnes) {
  const Model& model = robot_.model;
  const MobileBase& base = GetParam();
  ASSERT_EQ(model.wheels().size(), base.contacts.size());
  for (const Vec3& expected : base.contacts) {
    bool found = false;
    for (const Wheel& wheel : model.wheels())
      found =
          found || (inPlatformFrame(model, wheel.contact) - expected).norm() < kContactTolerance;
    EXPECT_TRUE(found) << "no contact at " << expected.transpose();
  }
  // The polygon: the hull's corners, counterclockwise, starting anywhere.
  ASSERT_EQ(model.polygon().size(), base.corners.size());
  const auto index = [&](const Vec3& corner) {
    for (std::size_t i = 0; i < model.polygon().size(); ++i) {
      const Vec3 vertex =
          inPlatformFrame(model, Vec3(model.polygon()[i].x(), model.polygon()[i].y(), 0.0));
      if ((vertex - corner).norm() < kContactTolerance) return static_cast<int>(i);
    }
    return -1;
  };
  const int start = index(base.corners[0]);
  ASSERT_GE(start, 0);
  const auto n = static_cast<int>(base.corners.size());
  for (int k = 0; k < n; ++k)
    EXPECT_EQ(index(base.corners[static_cast<std::size_t>(k)]), (start + k) % n) << k;
}

TEST_P(MobileBases, DriveTypeAndSourcesAreReported) {
  EXPECT_EQ(robot_.model.drive(), GetParam().drive);
  std::string all;
  for (const std::string& sentence : robot_.detected) all += sentence + "\n";
  EXPECT_TRUE(contains(all, std::string("drive: ") + toString(GetParam().drive))) << all;
  for (const std::string& source : GetParam().sources)
    EXPECT_TRUE(contains(all, source)) << source << "\n" << all;
}

TEST_P(MobileBases, TomEqualsTheIndependentReferenceOnRandomMovingStates) {
  expectTomEqualsTheReference(robot_.model, 7, 1000);
}

// The platform is one rigid body: the massless base_footprint root, the chassis on base_link
// (30 kg), both wheels (1.2 kg each), the ball caster (0.3 kg), the swivel fork and its wheel
// (0.2 kg each); the moment-height measure uses it (defined, positive at rest).
TEST(MobileBasePlatform, IsEveryLinkOutsideTheArm) {
  const LoadedRobot robot = load(testModel("mobile_bases/diff_casters.urdf"));
  EXPECT_NEAR(robot.model.platform().mass, 30.0 + 2 * 1.2 + 0.3 + 0.2 + 0.2, kTight);
  Workspace ws = makeWorkspace(robot.model);
  const Report& report = evaluate(robot.model, robot.parameters, makeState(robot.model), ws);
  EXPECT_TRUE(std::isfinite(report.momentHeightMeasure));
  EXPECT_GT(report.momentHeightMeasure, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Loader, MobileBases, ::testing::ValuesIn(bases()),
                         [](const ::testing::TestParamInfo<MobileBase>& info) {
                           return info.param.name;
                         });

}  // namespace
}  // namespace tipover::loader_test
