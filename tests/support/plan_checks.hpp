// The verified plan's check on random states of one model (docs/theory.md, "The verified
// plan"), shared by the core tests (paper robot, random robots) and the loader's tests of
// the third-party models.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/random_model.hpp"
#include "tipover/core/avoidance.hpp"

namespace tipover::test {

inline constexpr int kPlanStates = 1000;

// Margins that put the state inside Algorithm 1's trigger band, so avoidance runs.
inline Parameters inBand(Parameters parameters, double tomMax) {
  parameters.margins.tom1 = tomMax + 50.0;
  parameters.margins.tom2 = tomMax - 200.0;
  parameters.terrain.tractionCoefficient = 1e6;  // traction never lacking: the band decides
  return parameters;
}

// Each state: the plan's state one period on, evaluated afresh, gives the predicted σ and
// TOM_max; the state without (holding the command, built here) gives the predicted
// without; the plan's TOM_max is not above it, and along the horizon neither.
inline void checkPlans(const Model& model, const Parameters& base, test::Rng& rng) {
  AvoidanceWorkspace ws = makeAvoidanceWorkspace(model);
  Workspace fresh = makeWorkspace(model);
  State without = makeState(model);
  Suggestion nothing;
  nothing.jointRates = Eigen::VectorXd::Zero(model.jointCount());
  int moved = 0;
  for (int n = 0; n < kPlanStates; ++n) {
    const State state = test::randomMovingState(model, rng);
    const double tomMax = evaluate(model, base, state, fresh).tomMax;
    Parameters parameters = inBand(base, tomMax);
    parameters.scheme = static_cast<AvoidanceScheme>(1 + n % 3);
    parameters.sequential = n % 7 == 0;
    parameters.horizon = n % 2 == 0 ? 0.0 : 0.05;
    parameters.platformStepAxes = static_cast<PlatformStepAxes>(n % 3);
    const Suggestion& s = suggestAvoidance(model, parameters, state, ws);
    ASSERT_EQ(s.status, TipOverStatus::Avoiding) << n;

    const Report& next = evaluate(model, parameters, ws.next, fresh);
    EXPECT_NEAR(next.sigma, s.expectedSigma, 1e-9 * std::abs(s.expectedSigma)) << n;
    EXPECT_NEAR(next.tomMax, s.expectedTomMax, 1e-9 * std::abs(s.expectedTomMax)) << n;

    advanceState(model, parameters, state, nothing, without);
    const Report& held = evaluate(model, parameters, without, fresh);
    EXPECT_NEAR(held.tomMax, s.withoutTomMax, 1e-9 * std::abs(s.withoutTomMax)) << n;
    EXPECT_LE(s.expectedTomMax, held.tomMax) << n;
    EXPECT_LE(s.expectedSigma, std::max(s.sigma, held.sigma)) << n;
    EXPECT_LE(s.horizonTomMax, s.horizonTomMaxWithout) << n;
    moved += s.stepScale > 0.0;
  }
  // The check is not "do nothing" every time.
  EXPECT_GT(moved, kPlanStates / 10);
}

}  // namespace tipover::test
