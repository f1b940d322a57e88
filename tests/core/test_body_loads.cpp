// bodyLoads: each body's weight, d'Alembert force and couple, and the tool wrenches, one at a
// time. The recursive Newton–Euler of evaluate() is the independent truth: on random moving
// states of random trees (mimics, several tools, slopes, turning platforms) the loads sum to
// its applied force and moment, and their moments about each axis to its TOM (Eq. 30); at rest
// every d'Alembert load vanishes and the weights are m g.
#include <gtest/gtest.h>

#include "support/random_cases.hpp"
#include "tipover/core/body_loads.hpp"

namespace tipover {
namespace {

using test::forEachRandomCase;
using test::Rng;

TEST(BodyLoads, SumToTheAppliedWrenchAndEveryTom) {
  forEachRandomCase(1101, 200, [](Rng& rng) {
    const test::MovingCase moving = test::randomMovingCase(rng, 1e-6);
    const Model& model = moving.model();
    const Report& report = moving.report();
    const std::vector<BodyLoad> loads =
        bodyLoads(model, moving.state(), moving.evaluated.workspace);
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
    for (const BodyLoad& load : loads) {
      force += load.force();
      moment += load.momentAboutOrigin();
    }
    const double tolerance = 1e-9 * moving.scale;
    EXPECT_LT((force - report.appliedForce).norm(), tolerance);
    EXPECT_LT((moment - report.appliedMoment).norm(), tolerance);
    for (int axis = 0; axis < model.axisCount(); ++axis) {
      double tom = 0.0;
      for (const BodyLoad& load : loads) tom += momentAboutAxis(model, axis, load);
      EXPECT_NEAR(tom, report.tom[static_cast<std::size_t>(axis)], tolerance) << "axis " << axis;
    }
  });
}

TEST(BodyLoads, AtRestOnASlopeOnlyWeightsActThroughEachCom) {
  forEachRandomCase(1102, 100, [](Rng& rng) {
    const test::EvaluatedCase evaluated = test::evaluatedCase(rng, test::randomStateAtRestOnASlope);
    const Report& report = evaluated.workspace.report;
    const Vec3 g = evaluated.workspace.gravity;
    ASSERT_NEAR(g.norm(), 9.81, 1e-12);
    double mass = 0.0;
    Vec3 massMoment = Vec3::Zero();
    for (const BodyLoad& load : bodyLoads(evaluated.model, evaluated.state, evaluated.workspace)) {
      EXPECT_NE(load.kind, BodyLoad::Kind::ToolWrench);
      EXPECT_LT((load.weight - load.mass * g).norm(), 1e-12 * (1.0 + load.mass));
      EXPECT_LT(load.inertialForce.norm(), 1e-9 * (1.0 + load.mass));
      EXPECT_LT(load.couple.norm(), 1e-9 * (1.0 + load.mass));
      mass += load.mass;
      massMoment += load.mass * load.point;
    }
    // The points are the COMs: together they make the robot's mass and COM.
    EXPECT_NEAR(mass, report.mass, 1e-9 * report.mass);
    EXPECT_LT((massMoment / mass - report.com).norm(), 1e-9);
  });
}

}  // namespace
}  // namespace tipover
