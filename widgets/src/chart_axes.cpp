#include "tipover/widgets/chart_axes.hpp"

#include <QValueAxis>
#include <algorithm>
#include <array>
#include <cmath>

namespace tipover::studio {

NiceRange niceRange(double low, double high, int maxIntervals) {
  maxIntervals = std::max(1, maxIntervals);
  if (!(high > low)) {
    const double half = std::max(0.5, 0.05 * std::abs(low));
    low -= half;
    high = low + 2.0 * half;
  }
  double decade = std::pow(10.0, std::floor(std::log10((high - low) / maxIntervals)));
  for (;; decade *= 10.0) {
    for (const double mantissa : std::array<double, 3>{1.0, 2.0, 5.0}) {
      const double step = mantissa * decade;
      // A hair of tolerance: 0.3 / 0.1 is 2.9999999999999996.
      const double first = std::floor(low / step + 1e-9), last = std::ceil(high / step - 1e-9);
      const int intervals = static_cast<int>(std::lround(last - first));
      if (intervals <= maxIntervals) return {first * step, last * step, step, intervals};
    }
  }
}

void setNiceRange(QValueAxis* axis, double low, double high, int maxIntervals) {
  const NiceRange range = niceRange(low, high, maxIntervals);
  axis->setRange(range.low, range.high);
  axis->setTickType(QValueAxis::TicksFixed);
  axis->setTickCount(range.intervals + 1);
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(range.step) + 1e-9)));
  axis->setLabelFormat(QStringLiteral("%.%1f").arg(decimals));
}

}  // namespace tipover::studio
