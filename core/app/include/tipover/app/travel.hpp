// The teaching playback's picture of a run: where the platform has travelled over the ground,
// and how far the tip illustration has turned. The core's simulator records the platform's
// velocity ξ = [v_x, v_y, ω_z] (frame M) and its heading φ_m (S_M T, integrated from ω_z by
// the trapezoid) but not its position; travel() integrates it. The tip illustration is a
// picture past the model's end (TOM_max = 0, Eqs. 30–31), not a simulation of the fall.
#pragma once

#include <optional>
#include <vector>

#include "tipover/core/simulate.hpp"

namespace tipover {

// The pose of O_M on the ground plane, frame S: position (m) and heading φ_m (rad).
struct GroundPose {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;
};

// O_M's pose at every recorded sample, starting at (0, 0) with the run's first heading. Over
// each step the velocity in frame M is taken as the mean of its two ends and the yaw rate as
// the recorded heading's change over the step, held constant: the arc of a constant twist,
// exact for constant v and ω (a straight line, a circle).
[[nodiscard]] std::vector<GroundPose> travel(const SimulationHistory& history);

// The tip illustration's turn (rad) `seconds` after TOM_max passed 0: a constant angular
// acceleration up to a resting angle.
[[nodiscard]] double tipIllustrationAngle(double seconds);
inline constexpr double kTipIllustrationAcceleration = 1.5;  // rad/s²
inline constexpr double kTipIllustrationRestAngle = 0.6;     // rad, about 34°

// The run's first sample with TOM_max > 0 up to `sample` (where it tipped, if it has by
// then); none when there is none, or `sample` is outside the run.
[[nodiscard]] std::optional<int> firstTippingSample(const SimulationHistory& history, int sample);

}  // namespace tipover
