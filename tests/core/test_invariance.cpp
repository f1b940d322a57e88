// Invariances: what must not change the report (the workspace used, the heading on flat
// ground), what must mirror it (a mirror-symmetric robot in the mirrored state), and what
// must enter it linearly (the tool wrench, the payload mass).
#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <utility>

#include "support/checks.hpp"
#include "support/random_model.hpp"
#include "support/reference.hpp"
#include "tipover/core/evaluate.hpp"

namespace tipover::test {
namespace {

constexpr int kCases = 200;
// The compared reports differ only by rounding (1e-15 relative per operation); 1e-10 of a
// field's magnitude is far above that and far below any physical effect.
constexpr double kRelativeTolerance = 1e-10;

// Every value of a report, by field, so that two reports can be compared whole.
using ReportFields = std::vector<std::pair<std::string, Eigen::VectorXd>>;

Eigen::VectorXd scalar(double value) { return Eigen::VectorXd::Constant(1, value); }

ReportFields fieldsOf(const Report& r) {
  return {{"mass", scalar(r.mass)},
          {"com", r.com},
          {"baseForce", r.baseForce},
          {"baseMoment", r.baseMoment},
          {"platformForce", r.platformForce},
          {"platformMoment", r.platformMoment},
          {"appliedForce", r.appliedForce},
          {"appliedMoment", r.appliedMoment},
          {"tom", toEigen(r.tom)},
          {"tomMax", scalar(r.tomMax)},
          {"tomMaxAxis", scalar(r.tomMaxAxis)},
          {"tomOpt", toEigen(r.tomOpt)},
          {"deltaTom", toEigen(r.deltaTom)},
          {"sigma", scalar(r.sigma)},
          {"status", scalar(static_cast<int>(r.status))},
          {"reason", scalar(static_cast<int>(r.reason))},
          {"zmp", r.zmp},
          {"zmpDistance", toEigen(r.zmpDistance)},
          {"zmpMargin", scalar(r.zmpMargin)},
          {"forceAngle", toEigen(r.forceAngle)},
          {"forceAngleMeasure", scalar(r.forceAngleMeasure)},
          {"momentHeight", toEigen(r.momentHeight)},
          {"momentHeightMeasure", scalar(r.momentHeightMeasure)},
          {"supportForces", toEigen(r.supportForces)},
          {"tractionForce", r.tractionForce},
          {"normalForce", scalar(r.normalForce)},
          {"tractionOk", scalar(r.tractionOk)},
          {"icrDefined", scalar(r.icrDefined)},
          {"icrOffsetX", scalar(r.icrOffsetX)},
          {"icrOffsetY", scalar(r.icrOffsetY)}};
}

double magnitude(const Eigen::VectorXd& values) {
  return values.size() == 0 ? 0.0 : values.cwiseAbs().maxCoeff();
}

// Field by field within kRelativeTolerance of the field's magnitude (exactly when
// `exact`).
void expectSameReport(const Report& expected, const Report& actual, bool exact) {
  const ReportFields want = fieldsOf(expected);
  const ReportFields got = fieldsOf(actual);
  for (std::size_t f = 0; f < want.size(); ++f) {
    const double tolerance = exact ? 0.0 : kRelativeTolerance * (1.0 + magnitude(want[f].second));
    EXPECT_TRUE(allNear(want[f].second, got[f].second, tolerance)) << want[f].first;
  }
}

// The report depends on the state alone: the same state in a fresh workspace, in one that
// evaluated another state before, and again in the first one, gives identical numbers.
TEST(Invariance, ReportDependsOnlyOnTheState) {
  Rng rng(3001);
  for (int c = 0; c < kCases; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const Model model = randomModel(rng);
    const State state = randomMovingState(model, rng);
    const State other = randomMovingState(model, rng);

    Workspace fresh = makeWorkspace(model);
    const Report first = evaluate(model, defaultParameters(model), state, fresh);
    Workspace used = makeWorkspace(model);
    static_cast<void>(evaluate(model, defaultParameters(model), other, used));
    expectSameReport(first, evaluate(model, defaultParameters(model), state, used), true);
    static_cast<void>(evaluate(model, defaultParameters(model), other, fresh));
    expectSameReport(first, evaluate(model, defaultParameters(model), state, fresh), true);
  }
}

// On flat ground the heading only turns M about the gravity direction: nothing changes.
TEST(Invariance, HeadingOnFlatGroundChangesNothing) {
  Rng rng(3002);
  for (int c = 0; c < kCases; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const Model model = randomModel(rng);
    State state = randomMovingState(model, rng);
    state.slope = 0.0;
    state.heading = 0.0;
    Workspace workspace = makeWorkspace(model);
    const Report reference = evaluate(model, defaultParameters(model), state, workspace);
    state.heading = uniform(rng, -std::numbers::pi, std::numbers::pi);
    SCOPED_TRACE("heading " + std::to_string(state.heading));
    expectSameReport(reference, evaluate(model, defaultParameters(model), state, workspace), false);
  }
}

// A robot symmetric about the x–z plane of M, in the mirrored state (joints, platform motion,
// heading, payload, tool wrench reflected), gives the mirrored report: equal TOMs on mirrored
// axes, equal support forces on mirrored contacts, polar vectors with y negated, moments
// (axial) with x and z negated.
TEST(Invariance, MirroredStateOfASymmetricRobotMirrorsTheReport) {
  Rng rng(3003);
  const Vec3 polar(1.0, -1.0, 1.0);
  const Vec3 axial(-1.0, 1.0, -1.0);
  for (int c = 0; c < kCases; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const SymmetricModel symmetric = randomSymmetricModel(rng);
    const Model& model = symmetric.model;
    const State state = randomMovingState(model, rng);
    Workspace workspace = makeWorkspace(model);
    const Report original = evaluate(model, defaultParameters(model), state, workspace);
    Workspace mirroredWorkspace = makeWorkspace(model);
    const Report& mirrored = evaluate(model, defaultParameters(model),
                                      mirroredState(symmetric, state), mirroredWorkspace);

    const auto permuted = [](const std::vector<double>& values, const std::vector<int>& map) {
      std::vector<double> result(values.size());
      for (std::size_t i = 0; i < values.size(); ++i) result[map[i]] = values[i];
      return result;
    };
    const auto tolerance = [](const auto& values) {
      return kRelativeTolerance * (1.0 + magnitude(Eigen::VectorXd(values)));
    };
    const auto expectMirrored = [&](const char* name, const std::vector<double>& values,
                                    const std::vector<double>& mirroredValues,
                                    const std::vector<int>& map) {
      EXPECT_TRUE(allNear(permuted(values, map), mirroredValues, tolerance(toEigen(values))))
          << name;
    };
    const std::vector<int>& axes = symmetric.mirroredAxis;
    expectMirrored("tom", original.tom, mirrored.tom, axes);
    expectMirrored("tomOpt", original.tomOpt, mirrored.tomOpt, axes);
    expectMirrored("deltaTom", original.deltaTom, mirrored.deltaTom, axes);
    expectMirrored("zmpDistance", original.zmpDistance, mirrored.zmpDistance, axes);
    expectMirrored("forceAngle", original.forceAngle, mirrored.forceAngle, axes);
    expectMirrored("momentHeight", original.momentHeight, mirrored.momentHeight, axes);
    expectMirrored("supportForces", original.supportForces, mirrored.supportForces,
                   symmetric.mirroredVertex);

    const auto expectScalar = [&](const char* name, double value, double mirroredValue) {
      EXPECT_NEAR(value, mirroredValue, kRelativeTolerance * (1.0 + std::abs(value))) << name;
    };
    expectScalar("mass", original.mass, mirrored.mass);
    expectScalar("tomMax", original.tomMax, mirrored.tomMax);
    expectScalar("sigma", original.sigma, mirrored.sigma);
    expectScalar("zmpMargin", original.zmpMargin, mirrored.zmpMargin);
    expectScalar("forceAngleMeasure", original.forceAngleMeasure, mirrored.forceAngleMeasure);
    expectScalar("momentHeightMeasure", original.momentHeightMeasure, mirrored.momentHeightMeasure);
    expectScalar("normalForce", original.normalForce, mirrored.normalForce);
    expectScalar("icrOffsetX", original.icrOffsetX, mirrored.icrOffsetX);
    expectScalar("icrOffsetY", -original.icrOffsetY, mirrored.icrOffsetY);
    EXPECT_EQ(original.status, mirrored.status);
    EXPECT_EQ(original.tractionOk, mirrored.tractionOk);

    const auto expectVector = [&](const char* name, const auto& value, const auto& reflect,
                                  const auto& mirroredValue) {
      using Vector = std::decay_t<decltype(mirroredValue)>;
      const Vector expected = reflect.cwiseProduct(value);
      EXPECT_TRUE(allNear(expected, mirroredValue, tolerance(value))) << name;
    };
    expectVector("com", original.com, polar, mirrored.com);
    expectVector("baseForce", original.baseForce, polar, mirrored.baseForce);
    expectVector("baseMoment", original.baseMoment, axial, mirrored.baseMoment);
    expectVector("platformForce", original.platformForce, polar, mirrored.platformForce);
    expectVector("platformMoment", original.platformMoment, axial, mirrored.platformMoment);
    expectVector("appliedForce", original.appliedForce, polar, mirrored.appliedForce);
    expectVector("appliedMoment", original.appliedMoment, axial, mirrored.appliedMoment);
    expectVector("zmp", original.zmp, Vec2(1.0, -1.0), mirrored.zmp);
    expectVector("tractionForce", original.tractionForce, Vec2(1.0, -1.0), mirrored.tractionForce);
  }
}

// The loads that are sums over bodies and the tool wrench, for one report.
ReportFields linearFieldsOf(const Report& r) {
  return {{"tom", toEigen(r.tom)},
          {"baseForce", r.baseForce},
          {"baseMoment", r.baseMoment},
          {"appliedForce", r.appliedForce},
          {"appliedMoment", r.appliedMoment},
          {"supportForces", toEigen(r.supportForces)},
          {"normalForce", scalar(r.normalForce)}};
}

// f(2a) − f(a) = f(a) − f(0) for every linear field, given the reports at 0, a and 2a.
void expectAffine(const Report& atZero, const Report& atOne, const Report& atTwo) {
  const ReportFields f0 = linearFieldsOf(atZero);
  const ReportFields f1 = linearFieldsOf(atOne);
  const ReportFields f2 = linearFieldsOf(atTwo);
  for (std::size_t f = 0; f < f0.size(); ++f) {
    const double scale =
        std::max({magnitude(f0[f].second), magnitude(f1[f].second), magnitude(f2[f].second)});
    const Eigen::VectorXd firstStep = f1[f].second - f0[f].second;
    const Eigen::VectorXd secondStep = f2[f].second - f1[f].second;
    EXPECT_TRUE(allNear(firstStep, secondStep, kRelativeTolerance * (1.0 + scale))) << f0[f].first;
  }
}

// The tool wrench enters every load linearly (Eq. 26 is the recursion's last term).
TEST(Invariance, ToolWrenchEntersLinearly) {
  Rng rng(3004);
  for (int c = 0; c < kCases; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const Model model = randomModel(rng);
    State state = randomMovingState(model, rng);
    const Vec6 wrench = state.toolWrench;
    Workspace workspace = makeWorkspace(model);
    state.toolWrench.setZero();
    const Report atZero = evaluate(model, defaultParameters(model), state, workspace);
    state.toolWrench = wrench;
    const Report atOne = evaluate(model, defaultParameters(model), state, workspace);
    state.toolWrench = 2.0 * wrench;
    const Report atTwo = evaluate(model, defaultParameters(model), state, workspace);
    expectAffine(atZero, atOne, atTwo);
  }
}

// The payload mass at a fixed COM enters every load linearly.
TEST(Invariance, PayloadMassEntersLinearly) {
  Rng rng(3005);
  for (int c = 0; c < kCases; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const Model model = randomModel(rng);
    State state = randomMovingState(model, rng);
    const double mass = uniform(rng, 0.5, 5.0);
    Workspace workspace = makeWorkspace(model);
    state.payload.mass = 0.0;
    const Report atZero = evaluate(model, defaultParameters(model), state, workspace);
    state.payload.mass = mass;
    const Report atOne = evaluate(model, defaultParameters(model), state, workspace);
    state.payload.mass = 2.0 * mass;
    const Report atTwo = evaluate(model, defaultParameters(model), state, workspace);
    expectAffine(atZero, atOne, atTwo);
    EXPECT_NEAR(atTwo.mass - atOne.mass, mass, kRelativeTolerance * atTwo.mass);
  }
}

}  // namespace
}  // namespace tipover::test
