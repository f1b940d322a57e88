// Our own Table 3 (Section V.A, paper-wmm), pinned. This is a regression pin, not a proof:
// the physics behind these numbers is checked against independent truths elsewhere (statics,
// momentum balance, the d'Alembert reference, KDL). A change that moves one of these numbers
// must be deliberate: update the value here, say why in the commit, and update
// docs/theory.md's comparison with the paper.
#include <gtest/gtest.h>

#include "support/paper_robot.hpp"
#include "tipover/core/paper_cases.hpp"
#include "tipover/core/simulate.hpp"

namespace tipover {
namespace {

struct PinnedRow {
  int caseNumber;
  AvoidanceScheme scheme;
  double maxAbsDeltaTom;  // N·m
  double tomMax;          // N·m
  double rmsSqrtSigma;    // N·m
};

// `tipover paper table3 --json`, December 2026, after issue 9 (the verified plan; scheme 3
// steps the arm and v_x together; the ramp replaced by the shaped acceleration).
constexpr PinnedRow kPinned[] = {
    {3, AvoidanceScheme::None, 101.67749638313967, -412.99140061686046, 108.58769531614145},
    {3, AvoidanceScheme::ArmAdjustment, 106.05744282202807, -412.9923632664645, 108.57858314093359},
    {4, AvoidanceScheme::ArmAndPlatform, 97.66319022969265, -417.36022181968167, 78.0443907352004},
};

// The runs integrate 2000 steps; a rounding-level change in the arithmetic may move the last
// digits, not the fourth significant one.
constexpr double kTolerance = 1e-6;  // N·m

TEST(Table3Pinned, OurNumbersAreTheOnesDocumented) {
  const Model& model = test_support::paperRobot();
  for (const PinnedRow& row : kPinned) {
    SCOPED_TRACE("case " + std::to_string(row.caseNumber) + " scheme " +
                 std::to_string(static_cast<int>(row.scheme)));
    const SimulationSummary ours = simulate(model, paperCase(model, test_support::paperParameters(),
                                                             row.caseNumber, row.scheme))
                                       .summary;
    EXPECT_NEAR(ours.maxAbsDeltaTom, row.maxAbsDeltaTom, kTolerance);
    EXPECT_NEAR(ours.tomMax, row.tomMax, kTolerance);
    EXPECT_NEAR(ours.rmsSqrtSigma, row.rmsSqrtSigma, kTolerance);
    EXPECT_TRUE(ours.stable);
  }
}

}  // namespace
}  // namespace tipover
