#include "tipover/app/travel.hpp"

#include <algorithm>
#include <cmath>

namespace tipover {

namespace {

// sin(a)/a and (1 − cos a)/a, continued to a = 0.
double sinc(double a) { return std::abs(a) < 1e-8 ? 1.0 - a * a / 6.0 : std::sin(a) / a; }
double cosc(double a) { return std::abs(a) < 1e-8 ? 0.5 * a : (1.0 - std::cos(a)) / a; }

}  // namespace

std::vector<GroundPose> travel(const SimulationHistory& history) {
  const std::size_t samples = history.time.size();
  std::vector<GroundPose> poses(samples);
  if (samples == 0) return poses;
  poses[0].heading = history.heading[0];
  for (std::size_t k = 0; k + 1 < samples; ++k) {
    const double dt = history.time[k + 1] - history.time[k];
    const double turn = history.heading[k + 1] - history.heading[k];  // ω dt
    const auto column = static_cast<Eigen::Index>(k);
    const Eigen::Vector2d v = 0.5 * (history.platformVelocity.col(column).head<2>() +
                                     history.platformVelocity.col(column + 1).head<2>());
    // The displacement in frame M at the step's start of a constant twist (v, ω) over dt.
    const Eigen::Vector2d inM(dt * (sinc(turn) * v.x() - cosc(turn) * v.y()),
                              dt * (cosc(turn) * v.x() + sinc(turn) * v.y()));
    const double c = std::cos(history.heading[k]);
    const double s = std::sin(history.heading[k]);
    poses[k + 1].x = poses[k].x + c * inM.x() - s * inM.y();
    poses[k + 1].y = poses[k].y + s * inM.x() + c * inM.y();
    poses[k + 1].heading = history.heading[k + 1];
  }
  return poses;
}

double tipIllustrationAngle(double seconds) {
  const double t = std::max(0.0, seconds);
  return std::min(kTipIllustrationRestAngle, 0.5 * kTipIllustrationAcceleration * t * t);
}

std::optional<int> firstTippingSample(const SimulationHistory& history, int sample) {
  if (sample < 0 || sample >= static_cast<int>(history.tomMax.size())) return std::nullopt;
  for (int k = 0; k <= sample; ++k)
    if (history.tomMax[static_cast<std::size_t>(k)] > 0.0) return k;
  return std::nullopt;
}

}  // namespace tipover
