#include "tipover/widgets/playback.hpp"

#include <QFileInfo>
#include <QObject>
#include <algorithm>
#include <cmath>

namespace tipover::studio {

QString ScenarioSource::title() const {
  if (isAutoAvoid()) return QObject::tr("auto-avoid for %1 s").arg(autoAvoidSeconds);
  if (!isPaperCase()) return QFileInfo(file).fileName();
  const QString lambdaText = paperCase == 1 ? QObject::tr(" (λ = %1)").arg(lambda) : QString();
  return QObject::tr("paper case %1%2, scheme %3")
      .arg(paperCase)
      .arg(lambdaText)
      .arg(static_cast<int>(scheme));
}

int Playback::sampleAt(double seconds) const {
  const std::vector<double>& time = simulation.history.time;
  const auto after = std::lower_bound(time.begin(), time.end(), seconds);
  if (after == time.begin()) return 0;
  if (after == time.end()) return samples() - 1;
  const auto before = after - 1;
  return static_cast<int>((seconds - *before <= *after - seconds ? before : after) - time.begin());
}
}  // namespace tipover::studio
