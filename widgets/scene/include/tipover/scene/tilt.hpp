// The tip illustration of the teaching playback: the robot's part of a scene (its shapes,
// COM and lines) turned about one support polygon axis, outwards, while the ground,
// the polygon and its labels stay. Pure geometry for a picture, not a simulation of the fall: the
// core stops at TOM_max = 0 (Eqs. 30–31), past which the paper's model no longer holds.
#pragma once

#include "tipover/scene/scene.hpp"

namespace tipover::studio {

// Turns the robot about axis `axis` (polygon vertex axis → axis + 1) by `angle` radians
// (≥ 0), the top moving away from the polygon's centroid. An axis the scene lacks leaves it.
void tiltAboutAxis(Scene& scene, int axis, float angle);

}  // namespace tipover::studio
