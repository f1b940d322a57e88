// The Explain data: the critical TOM split by cause, the resultant through the COM and the
// lever arm. Independent truths: the terms sum to the TOM; each term is the TOM less the TOM
// re-evaluated by evaluate() without that cause (platform and arm: without a yaw rate, with
// one the two together; the payload: at rest); the resultant's force moment plus its couple is the
// TOM; lever arm × force across the axis = the force's moment; at rest on a slope, the closed-form
// statics of a body on an incline.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "support/paper_robot.hpp"
#include "tipover/app/explain.hpp"
#include "tipover/app/report_content.hpp"
#include "tipover/app/robot.hpp"
#include "tipover/core/geometry.hpp"

namespace tipover {
namespace {

using test_support::loadedPaperRobot;
using test_support::paperParameters;
using test_support::paperRobot;

double tomAbout(const State& state, int axis) {
  Workspace ws = makeWorkspace(paperRobot());
  return evaluate(paperRobot(), paperParameters(), state, ws).tom[static_cast<std::size_t>(axis)];
}

// The arm half stretched and moving, 8 kg held, braking, a tool force; no yaw rate.
State movingWithoutYawRate() {
  State state = initialState(loadedPaperRobot());
  state.q << 0.3, 1.2, -0.6, 0.4, 0.5, -0.2;
  state.qd << 0.4, -0.3, 0.5, 0.2, -0.6, 0.3;
  state.qdd << -1.0, 2.0, 1.5, -0.5, 0.8, 1.2;
  state.platform.velocity = Vec3(0.6, 0.0, 0.0);
  state.platform.acceleration = Vec3(-2.5, 0.4, 0.3);
  state.slope = radians(6.0);
  state.heading = radians(20.0);
  state.payload.mass = 8.0;
  state.toolWrench << 15.0, -10.0, 20.0, 1.0, -2.0, 0.5;
  return state;
}

struct Explained {
  Workspace ws;
  Explanation explanation;
};
Explained explained(const State& state) {
  Explained e{makeWorkspace(paperRobot()), {}};
  evaluate(paperRobot(), paperParameters(), state, e.ws);
  e.explanation = explain(loadedPaperRobot(), state, e.ws);
  return e;
}

TEST(TomTerms, SumToTheTomOfEveryAxis) {
  State state = movingWithoutYawRate();
  state.platform.velocity.z() = 0.7;  // with the cross terms too
  Explained e = explained(state);
  for (int axis = 0; axis < paperRobot().axisCount(); ++axis) {
    const TomTerms terms = tomTerms(paperRobot(), state, e.ws, axis);
    const double tom = e.ws.report.tom[static_cast<std::size_t>(axis)];
    EXPECT_NEAR(terms.total(), tom, 1e-9 * std::abs(terms.gravity)) << "axis " << axis;
  }
}

TEST(TomTerms, EachIsTheTomLessTheTomWithoutItsCause) {
  const State state = movingWithoutYawRate();
  const Explained e = explained(state);
  const int axis = e.explanation.axis;
  const TomTerms& t = e.explanation.terms;
  const double tom = e.explanation.tom;
  const double tolerance = 1e-9 * std::abs(t.gravity);
  ASSERT_GT(std::abs(t.platform), 1.0);  // every cause is there
  ASSERT_GT(std::abs(t.arm), 0.1);
  ASSERT_GT(std::abs(t.payload), 1.0);
  ASSERT_GT(std::abs(t.tool), 1.0);

  State withoutTool = state;
  withoutTool.toolWrench.setZero();
  EXPECT_NEAR(t.tool, tom - tomAbout(withoutTool, axis), tolerance);
  State armStill = state;
  armStill.qd.setZero();
  armStill.qdd.setZero();
  EXPECT_NEAR(t.arm, tom - tomAbout(armStill, axis), tolerance);
  State platformStill = state;
  platformStill.platform = PlatformMotion{};
  EXPECT_NEAR(t.platform, tom - tomAbout(platformStill, axis), tolerance);
  // Gravity is what is left with nothing moving, no payload and no tool force.
  State staticOnly = armStill;
  staticOnly.platform = PlatformMotion{};
  staticOnly.payload.mass = 0.0;
  staticOnly.toolWrench.setZero();
  EXPECT_NEAR(t.gravity, tomAbout(staticOnly, axis), tolerance);
  // The payload's weight is what it adds at rest (moving, its d'Alembert force is the
  // platform's or the arm's: mass × acceleration is not linear in either).
  State staticWithPayload = staticOnly;
  staticWithPayload.payload = state.payload;
  EXPECT_NEAR(t.payload, tomAbout(staticWithPayload, axis) - tomAbout(staticOnly, axis), tolerance);
}

// With a yaw rate the Coriolis terms couple the platform's motion and the joints' rates: the
// split of those two is a convention, their sum is not.
TEST(TomTerms, WithAYawRatePlatformAndArmTogetherAreTheTomLessTheTomWithNeither) {
  State state = movingWithoutYawRate();
  state.platform.velocity.z() = 0.8;
  const Explained e = explained(state);
  const TomTerms& t = e.explanation.terms;
  State still = state;
  still.qd.setZero();
  still.qdd.setZero();
  still.platform = PlatformMotion{};
  EXPECT_NEAR(t.platform + t.arm, e.explanation.tom - tomAbout(still, e.explanation.axis),
              1e-9 * std::abs(t.gravity));
}

TEST(Explanation, TheResultantsMomentAboutTheAxisIsTheTomAndTheLeverArmTimesTheForce) {
  const Explained e = explained(movingWithoutYawRate());
  const Explanation& x = e.explanation;
  EXPECT_EQ(x.axis, e.ws.report.tomMaxAxis);
  EXPECT_NEAR(x.forceMoment + x.coupleMoment, x.tom, 1e-9 * std::abs(x.tom) + 1e-9);
  EXPECT_NEAR(x.leverArm * x.forceAcrossAxis, std::abs(x.forceMoment), 1e-9 * x.resultant.norm());
  // The lever arm is perpendicular to the axis and to the resultant.
  const Vec3 lever = x.leverOnResultant - x.leverOnAxis;
  EXPECT_NEAR(lever.dot((x.axisTo - x.axisFrom).normalized()), 0.0, 1e-12);
  EXPECT_NEAR(lever.dot(x.resultant.normalized()), 0.0, 1e-12);
  // Its feet lie on the axis line and on the line through the COM along the resultant.
  EXPECT_NEAR((x.leverOnAxis - x.axisFrom).cross(x.axisTo - x.axisFrom).norm(), 0.0, 1e-12);
  EXPECT_NEAR((x.leverOnResultant - x.com).cross(x.resultant).norm(), 0.0, 1e-9);
}

// At rest facing uphill on a slope θ: only the weight m g acts, through the COM (no couple);
// along the ground m g sin θ, normal to it m g cos θ; the rear (downhill) edge's TOM is
// −m g (d cos θ − h sin θ), with d the COM's distance inside the edge and h its height, and
// the lever arm is d cos θ − h sin θ.
TEST(Explanation, AtRestOnASlopeIsTheStaticsOfABodyOnAnIncline) {
  const Model& model = paperRobot();
  for (const double degreesOfSlope : {0.0, 5.0, 12.0}) {
    State state = initialState(loadedPaperRobot());
    state.slope = radians(degreesOfSlope);
    state.heading = 0.0;
    Workspace ws = makeWorkspace(model);
    const Report& report = evaluate(model, paperParameters(), state, ws);
    const double theta = state.slope, weight = report.mass * 9.81;
    const Explanation x = explain(loadedPaperRobot(), state, ws);
    EXPECT_NEAR(x.weightAlongGround.norm(), weight * std::sin(theta), 1e-9 * weight);
    EXPECT_NEAR(-x.weightNormalToGround.z(), weight * std::cos(theta), 1e-9 * weight);
    EXPECT_LT(x.couple.norm(), 1e-9 * weight);
    for (const double nothing : {x.terms.platform, x.terms.arm, x.terms.tool})
      EXPECT_LT(std::abs(nothing), 1e-12 * weight);
    int rearAxes = 0;
    for (int axis = 0; axis < model.axisCount(); ++axis) {
      if (edgeWord(model, axis) != "rear") continue;
      ++rearAxes;
      const double d = report.com.x() - model.polygon()[static_cast<std::size_t>(axis)].x();
      const double h = report.com.z();
      const double lever = d * std::cos(theta) - h * std::sin(theta);
      EXPECT_NEAR(report.tom[static_cast<std::size_t>(axis)], -weight * lever, 1e-9 * weight);
      if (axis == x.axis) {
        EXPECT_NEAR(x.leverArm, lever, 1e-9);
      }
    }
    EXPECT_EQ(rearAxes, 1);
  }
}

TEST(ExplainSentence, NamesTheEdgeTheMarginAndWhatUsesIt) {
  State state = initialState(loadedPaperRobot());
  state.q << 0.0, 1.5707963267948966, -0.2, 0.0, 0.3, 0.0;  // stretched forward
  state.platform.velocity = Vec3(0.3, 0.0, 0.0);
  state.platform.acceleration = Vec3(-2.0, 0.0, 0.0);  // braking
  state.payload.mass = 10.0;
  const Explained e = explained(state);
  const Explanation& x = e.explanation;
  ASSERT_LT(x.tom, 0.0);
  ASSERT_GT(x.terms.platform, 0.0);
  const std::string sentence = explainSentence(paperRobot(), state, x);
  EXPECT_NE(sentence.find("The front edge (" + x.axisName + ")"), std::string::npos) << sentence;
  EXPECT_NE(sentence.find(reportNumber(-x.tom, 1) + " N·m from tipping"), std::string::npos)
      << sentence;
  EXPECT_NE(sentence.find("the weight holds it with " + reportNumber(-x.terms.gravity, 1)),
            std::string::npos)
      << sentence;
  EXPECT_NE(sentence.find("braking uses " + reportNumber(x.terms.platform, 1) + " N·m of that"),
            std::string::npos)
      << sentence;
  EXPECT_NE(sentence.find("the payload " + reportNumber(x.terms.payload, 1)), std::string::npos)
      << sentence;
  EXPECT_NE(sentence.find(reportNumber(x.leverArm, 3) + " m inside"), std::string::npos)
      << sentence;
}

}  // namespace
}  // namespace tipover
