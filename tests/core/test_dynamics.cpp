// Dynamics: a moving, turning platform carrying a moving arm. Every load the evaluation
// reports is checked against the direct d'Alembert sum over the bodies, with each body's
// inertial acceleration, angular velocity and angular acceleration taken by finite
// differences of the tests' own forward kinematics along the state's trajectory.
#include <gtest/gtest.h>

#include <string>

#include "support/checks.hpp"
#include "support/random_cases.hpp"
#include "support/random_model.hpp"
#include "support/reference.hpp"
#include "tipover/core/evaluate.hpp"

namespace tipover::test {
namespace {

constexpr int kCases = 300;

// Step of the 5-point stencils. Their truncation error is h⁴/90·|x⁽⁶⁾|; with positions up
// to L ≈ 2 m and the fastest body turning at Ω ≲ 15 rad/s (seven joints at 2 rad/s, 4 rad/s²,
// plus the platform), |x⁽⁶⁾| ≲ L Ω⁶ ≈ 2e7 m/s⁶, so ≈ 1.4e-8 m/s² at h = 5e-4 s. Rounding
// adds (1+16+30+16+1)/12 · ε L / h² ≈ 1e-8 m/s². Worst case ≈ 3e-8 m/s² against the
// ≥ 9.81 m/s² of gravity in every load: relative 3e-9.
constexpr double kStep = 5e-4;
// Tolerance relative to loadScale (Σ m (|g| + |a|)(1 m + |c|) + …): 3× the worst-case
// finite-difference error above (measured over these cases: at most 1.1e-10).
constexpr double kFiniteDifferenceTolerance = 1e-8;
// For the reference's own accelerations (m/s², rad/s, rad/s²): 3× the bound above.
constexpr double kMotionTolerance = 1e-7;
// For quantities that involve no finite difference (mass, COM).
constexpr double kRelativeTolerance = 1e-10;

// The reference's own accelerations against rigid-body kinematics in closed form: the
// platform COM c, fixed in M, accelerates by (v̇_x − ω v_y, v̇_y + ω v_x, 0) + ω̇ẑ × c
// + ωẑ × (ωẑ × c), and turns at (0, 0, ω) with (0, 0, ω̇).
TEST(DynamicsReference, PlatformMotionMatchesClosedForm) {
  Rng rng(2001);
  for (int c = 0; c < kCases; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const Model model = randomModel(rng);
    const State state = randomMovingState(model, rng);
    const BodyMotion platform = motionsByFiniteDifferences(model, state, kStep).front();

    const Vec3 v = state.platform.velocity;
    const Vec3 dv = state.platform.acceleration;
    const Vec3 omega(0.0, 0.0, v.z());
    const Vec3 omegaDot(0.0, 0.0, dv.z());
    const Vec3 com = model.platform().com;
    const Vec3 expected = Vec3(dv.x() - v.z() * v.y(), dv.y() + v.z() * v.x(), 0.0) +
                          omegaDot.cross(com) + omega.cross(omega.cross(com));
    EXPECT_TRUE(allNear(expected, platform.comAcceleration, kMotionTolerance)) << "acceleration";
    EXPECT_TRUE(allNear(omega, platform.omega, kMotionTolerance)) << "omega";
    EXPECT_TRUE(allNear(omegaDot, platform.omegaDot, kMotionTolerance)) << "omegaDot";
  }
}

// With the platform still and only the first joint (revolute) moving, body 1 turns about
// that joint's axis at q̇₁ with q̈₁, and the arm root does not turn.
TEST(DynamicsReference, FirstJointRotationMatchesItsAxis) {
  Rng rng(2002);
  for (int c = 0; c < kCases; ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    ModelDescription description = randomModel(rng).description();
    description.joints[0].type = JointType::Revolute;
    const Model model(description);
    State state = randomStateAtRest(model, rng);
    state.qd[0] = uniform(rng, -2.0, 2.0);
    state.qdd[0] = uniform(rng, -4.0, 4.0);
    const std::vector<BodyMotion> motions = motionsByFiniteDifferences(model, state, kStep);

    const Vec3 axisInM =
        model.armRootRotation() * model.joints()[0].parentToJoint.rotation * model.joints()[0].axis;
    EXPECT_TRUE(allNear(Vec3::Zero(), motions[1].omega, kMotionTolerance)) << "arm root omega";
    EXPECT_TRUE(allNear(Vec3(state.qd[0] * axisInM), motions[2].omega, kMotionTolerance))
        << "omega";
    EXPECT_TRUE(allNear(Vec3(state.qdd[0] * axisInM), motions[2].omegaDot, kMotionTolerance))
        << "omegaDot";
  }
}

// Each moving case: the reference motions and the report.
// Eq. 29: what the arm subtree exerts on the platform about O_R is its gravity plus the
// tool wrench minus the rate of change of its momentum, i.e. the d'Alembert sum.
TEST(Dynamics, BaseWrenchIsTheArmSubtreeDalembertSum) {
  forEachRandomCase(2003, kCases, [](Rng& rng) {
    const MovingCase mc = randomMovingCase(rng, kStep);
    const double tolerance = kFiniteDifferenceTolerance * mc.scale;
    const Report& report = mc.report();

    const Wrench expected = appliedLoadsAbout(mc.model(), mc.state(), mc.motions,
                                              BodySelection::ArmSubtree, mc.model().originR());
    EXPECT_TRUE(allNear(expected.force, report.baseForce, tolerance)) << "baseForce";
    EXPECT_TRUE(allNear(expected.moment, report.baseMoment, tolerance)) << "baseMoment";
  });
}

// Eq. 29 as a momentum balance, a second formulation: the base wrench is the subtree's
// gravity plus the tool wrench minus L̇ (force) and minus Ḣ about the inertial point where
// O_R is at this instant (moment), L and H differentiated numerically.
TEST(Dynamics, BaseWrenchIsGravityAndToolWrenchMinusMomentumRate) {
  forEachRandomCase(2007, kCases, [](Rng& rng) {
    const MovingCase mc = randomMovingCase(rng, kStep);
    const double tolerance = kFiniteDifferenceTolerance * mc.scale;
    const Report& report = mc.report();

    const Vec3& originR = mc.model().originR();
    const std::vector<BodyMotion> still(mc.motions.size());
    const Wrench gravityAndTool =
        appliedLoadsAbout(mc.model(), mc.state(), still, BodySelection::ArmSubtree, originR);
    const Wrench momentumRate = armMomentumRateAbout(mc.model(), mc.state(), originR, kStep);
    EXPECT_TRUE(
        allNear(Vec3(gravityAndTool.force - momentumRate.force), report.baseForce, tolerance))
        << "baseForce";
    EXPECT_TRUE(
        allNear(Vec3(gravityAndTool.moment - momentumRate.moment), report.baseMoment, tolerance))
        << "baseMoment";
  });
}

// Eq. 33: the platform's own gravity and d'Alembert loads about O_M.
TEST(Dynamics, PlatformLoadsAreThePlatformDalembertLoads) {
  forEachRandomCase(2004, kCases, [](Rng& rng) {
    const MovingCase mc = randomMovingCase(rng, kStep);
    const double tolerance = kFiniteDifferenceTolerance * mc.scale;
    const Report& report = mc.report();

    const Wrench expected = appliedLoadsAbout(mc.model(), mc.state(), mc.motions,
                                              BodySelection::PlatformOnly, Vec3::Zero());
    EXPECT_TRUE(allNear(expected.force, report.platformForce, tolerance)) << "platformForce";
    EXPECT_TRUE(allNear(expected.moment, report.platformMoment, tolerance)) << "platformMoment";
  });
}

// Eqs. 30–31: the applied loads are the sum over every body (platform included) and the tool
// wrench; TOM_i is their moment about axis i.
TEST(Dynamics, AppliedLoadsAndTomAreTheSumOverAllBodies) {
  forEachRandomCase(2005, kCases, [](Rng& rng) {
    const MovingCase mc = randomMovingCase(rng, kStep);
    const double tolerance = kFiniteDifferenceTolerance * mc.scale;
    const Report& report = mc.report();

    const Wrench expected =
        appliedLoadsAbout(mc.model(), mc.state(), mc.motions, BodySelection::All, Vec3::Zero());
    EXPECT_TRUE(allNear(expected.force, report.appliedForce, tolerance)) << "appliedForce";
    EXPECT_TRUE(allNear(expected.moment, report.appliedMoment, tolerance)) << "appliedMoment";
    EXPECT_TRUE(allNear(tipOverMoments(mc.model().polygon(), expected), report.tom, tolerance))
        << "TOM";
  });
}

// Mass and COM do not depend on the motion: the reference's sums at the state's q.
TEST(Dynamics, MassAndComOfAMovingRobot) {
  forEachRandomCase(2006, kCases, [](Rng& rng) {
    const auto [model, state, workspace] = evaluatedCase(rng, randomMovingState);
    const Report& report = workspace.report;

    const std::vector<BodyInM> bodies = bodiesInM(model, state.q, state.payload);
    const double mass = totalMass(bodies);
    const Vec3 com = centerOfMass(bodies);
    EXPECT_NEAR(report.mass, mass, kRelativeTolerance * mass);
    EXPECT_TRUE(allNear(com, report.com, kRelativeTolerance * (1.0 + com.norm()))) << "COM";
  });
}

}  // namespace
}  // namespace tipover::test
