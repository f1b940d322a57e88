// Chart axes on round numbers, one rule for every chart: the range widened to whole multiples
// of a step of 1, 2 or 5 × 10^k, with at most a given number of intervals, and the ticks on
// those multiples (200, 100, 0, −100 rather than 200, 33, −133).
#pragma once

class QValueAxis;

namespace tipover::studio {

struct NiceRange {
  double low = 0.0;
  double high = 1.0;
  double step = 0.2;
  int intervals = 5;
};

// The smallest step of 1, 2 or 5 × 10^k whose multiples around [low, high] take at most
// maxIntervals steps; an empty or reversed range is widened to a unit around it first.
[[nodiscard]] NiceRange niceRange(double low, double high, int maxIntervals = 5);

// The axis set to niceRange(low, high, maxIntervals), its labels with as many decimals as
// the step needs.
void setNiceRange(QValueAxis* axis, double low, double high, int maxIntervals = 5);

}  // namespace tipover::studio
