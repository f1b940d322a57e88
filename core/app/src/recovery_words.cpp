#include "tipover/app/recovery_words.hpp"

#include <cstdio>

namespace tipover {
namespace {

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value + 0.0);  // + 0.0: no "-0.000"
  return text;
}

template <typename Vector>
std::string vectorText(const Vector& values, int decimals) {
  std::string text;
  for (Eigen::Index i = 0; i < values.size(); ++i)
    text += (i ? ", " : "") + fixed(values[i], decimals);
  return "[" + text + "]";
}

}  // namespace

RecoveryWords recoveryWords(const RecoveryPlan& plan) {
  if (!plan.needed) return {};
  RecoveryWords words;
  // Past TOM_max = 0 somewhere along the best plan, the robot tips (Eqs. 30–31).
  const std::string failure = plan.peakTomMax > 0.0
                                  ? "nothing within the limits prevents tipping"
                                  : "nothing within the limits brings TOM_max below TOM_1";
  words.outcome = plan.reachesSafe ? "TOM_max below TOM_1 after " + fixed(plan.time, 2) +
                                         " s, at " + fixed(plan.tomMax, 3) + " N·m"
                                   : failure + "; the best: TOM_max " + fixed(plan.tomMax, 3) +
                                         " N·m after " + fixed(plan.time, 2) + " s, highest " +
                                         fixed(plan.peakTomMax, 3) + " N·m";
  words.platform = "acceleration to " + vectorText(plan.targetAcceleration, 3) +
                   " m/s², m/s², rad/s² (" + fixed(100 * plan.decelerationFraction, 0) +
                   " % of the deceleration limit, jerk-limited, stops at standstill)";
  words.arm = vectorText(plan.jointRates, 4) + " rad/s towards least sigma (" +
              fixed(100 * plan.armFraction, 0) + " % of the rate limits)";
  return words;
}

}  // namespace tipover
