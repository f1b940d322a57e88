// Statics: a robot at rest, where every tip-over moment has a closed form in the whole
// robot's mass and COM. The COM comes from the tests' own forward kinematics
// (support/reference), never from the workspace.
#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>
#include <string>

#include "support/checks.hpp"
#include "support/paper_robot.hpp"
#include "support/random_model.hpp"
#include "support/reference.hpp"
#include "tipover/core/evaluate.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover::test {
namespace {

constexpr int kCases = 300;
// Each expected value is a sum of a few dozen terms of size `scale`; double rounding stays
// below 1e-13·scale, any modelling error is far above 1e-10·scale.
constexpr double kRelativeTolerance = 1e-10;

// The closed form at rest (Eq. 30 with no motion): with r = COM − p_i and n_i = (o_y, −o_x)
// the outward normal of axis i, TOM_i = M (g_z d_i + h g·n_i), h the COM height and d_i the
// distance of the COM's ground projection inside axis i. On flat ground: −W d_i.
std::vector<double> closedFormStaticTom(const Model& model, double mass, const Vec3& com,
                                        const Vec3& gravity) {
  std::vector<double> tom;
  for (int i = 0; i < model.axisCount(); ++i) {
    const Vec3 o = axisDirection(model.polygon(), i);
    const double inside = signedDistanceToAxis(model.polygon(), i, com.head<2>());
    const double outwardGravity = gravity.x() * o.y() - gravity.y() * o.x();
    tom.push_back(mass * (gravity.z() * inside + com.z() * outwardGravity));
  }
  return tom;
}

double momentScale(const Model& model, double mass, const Vec3& com) {
  double lever = 0.0;
  for (const Vec2& vertex : model.polygon()) {
    lever = std::max(lever, (com - Vec3(vertex.x(), vertex.y(), 0.0)).norm());
  }
  return mass * kGravity * (1.0 + lever);
}

// Mass, COM and every TOM at rest against the closed form; the arm subtree's load on the
// platform against its weight and the moment of it about O_R.
void expectStaticsMatch(const Model& model, const State& state) {
  Workspace workspace = makeWorkspace(model);
  const Report& report = evaluate(model, defaultParameters(model), state, workspace);

  const std::vector<BodyInM> bodies = bodiesInM(model, state.q, state.payload);
  const double mass = totalMass(bodies);
  const Vec3 com = centerOfMass(bodies);
  const Vec3 gravity = gravityInM(state.slope, state.heading);
  const double scale = momentScale(model, mass, com);

  EXPECT_NEAR(report.mass, mass, kRelativeTolerance * mass);
  EXPECT_TRUE(allNear(com, report.com, kRelativeTolerance * (1.0 + com.norm()))) << "COM";
  EXPECT_TRUE(allNear(closedFormStaticTom(model, mass, com, gravity), report.tom,
                      kRelativeTolerance * scale))
      << "TOM";

  Vec3 armWeight = Vec3::Zero();
  Vec3 armMomentAboutR = Vec3::Zero();
  for (const BodyInM& body : bodies) {
    if (!body.inArmSubtree) continue;
    armWeight += body.mass * gravity;
    armMomentAboutR += (body.com - model.originR()).cross(body.mass * gravity);
  }
  EXPECT_TRUE(allNear(armWeight, report.baseForce, kRelativeTolerance * scale)) << "baseForce";
  EXPECT_TRUE(allNear(armMomentAboutR, report.baseMoment, kRelativeTolerance * scale))
      << "baseMoment";
}

TEST(Statics, FlatGroundRandomModelsGiveMinusWeightTimesDistance) {
  Rng rng(1001);
  for (int c = 0; c < kCases; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const Model model = randomModel(rng);
    expectStaticsMatch(model, randomStateAtRest(model, rng));
  }
}

TEST(Statics, SlopedGroundRandomModelsGiveTheMomentOfGravityInM) {
  Rng rng(1002);
  for (int c = 0; c < kCases; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const Model model = randomModel(rng);
    expectStaticsMatch(model, randomStateAtRestOnASlope(model, rng));
  }
}

TEST(Statics, PaperRobotAtRestOnFlatAndSlopedGround) {
  const Model& model = test_support::paperRobot();

  // The paper's initial configuration q_0 (Section V) with its 1 kg payload, flat ground.
  if (model.jointCount() == 6) {
    SCOPED_TRACE("paper q0");
    State state = makeState(model);
    const double pi = std::numbers::pi;
    state.q << pi / 12, pi / 2, -2 * pi / 3, 0.0, pi / 6, 0.0;
    state.payload.mass = 1.0;
    expectStaticsMatch(model, state);
  }

  Rng rng(1003);
  for (int c = 0; c < kCases; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    State state = randomStateAtRest(model, rng);
    if (c % 2 == 1) {
      state.slope = uniform(rng, -0.3, 0.3);
      state.heading = uniform(rng, -std::numbers::pi, std::numbers::pi);
    }
    expectStaticsMatch(model, state);
  }
}

}  // namespace
}  // namespace tipover::test
