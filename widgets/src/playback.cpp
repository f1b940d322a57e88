#include "tipover/widgets/playback.hpp"

#include <QFileInfo>
#include <QObject>
#include <algorithm>
#include <cmath>

#include "tipover/app/travel.hpp"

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
  return nearestSample(simulation.history.time, seconds);
}

int nearestSample(const std::vector<double>& time, double seconds) {
  const auto after = std::lower_bound(time.begin(), time.end(), seconds);
  if (after == time.begin()) return 0;
  if (after == time.end()) return static_cast<int>(time.size()) - 1;
  const auto before = after - 1;
  return static_cast<int>((seconds - *before <= *after - seconds ? before : after) - time.begin());
}

std::vector<Eigen::Vector2f> groundPath(const SimulationHistory& history) {
  std::vector<Eigen::Vector2f> path;
  for (const GroundPose& pose : travel(history))
    path.emplace_back(static_cast<float>(pose.x), static_cast<float>(pose.y));
  return path;
}

}  // namespace tipover::studio
