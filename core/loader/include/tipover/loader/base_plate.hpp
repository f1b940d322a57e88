// A fixed-base arm (no wheels) stood on a rectangular base plate: the plate is the support
// polygon the tip-over criteria need. It is asked for with LoadOptions::basePlate or the
// profile key "base_plate" (docs/profile-format.md).
//
// The plate is geometry of the model's visuals, nothing physical: its footprint is the x–y
// bounding box of what is fixed to the root link (the platform and the arm's root link, their
// meshes read with readMesh), in the platform link's frame.
#pragma once

#include <string>
#include <vector>

#include "tipover/loader/loader.hpp"

namespace tipover {

// A rectangle centred under the platform link's origin, edges along its x and y, in the plane
// z = height of the platform link frame. Metres.
struct BasePlate {
  double width = 0.4;   // along x
  double depth = 0.4;   // along y
  double height = 0.0;  // the lowest point of the root's geometry; 0 when it has none
};

// The plate under `robot`'s root: wide and deep enough, centred under the root link's origin,
// to hold the x–y bounding box of the visuals of the links no arm joint moves, at least
// 0.2 m a side and rounded up to 1 cm, on the plane of their lowest point. A robot whose
// root has no geometry (or only meshes that cannot be read) gets 0.4 × 0.4 m at z = 0.
[[nodiscard]] BasePlate basePlateFor(const LoadedRobot& robot);

// The plate suggested for the URDF of `options` (its profile and basePlate ignored): the
// robot is built in memory with a stand-in polygon, then basePlateFor(). Throws ModelError
// when the URDF fails for another reason.
[[nodiscard]] BasePlate suggestBasePlate(const LoadOptions& options);

// The four corners in the platform link frame, counterclockwise seen from above, starting at
// (+width/2, −depth/2).
[[nodiscard]] std::vector<Vec3> plateCorners(const BasePlate& plate);

// The robot profile that stands a robot on a plate of these sides:
// {"base_plate": {"width": w, "depth": d}}, ending in a newline.
[[nodiscard]] std::string plateProfileJson(const BasePlate& plate);

}  // namespace tipover
