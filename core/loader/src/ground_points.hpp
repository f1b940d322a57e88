// The lowest points of a link's geometry along the platform's −z: where a wheel, a caster or
// the chassis itself would touch flat ground (docs/profile-format.md, "Detection").
#pragma once

#include <string>
#include <vector>

#include "tipover/loader/loader.hpp"

namespace tipover::detail {

// Points of `shape` that lie within `tolerance` (m) of its lowest point along −z of the frame
// `shapeFrame` is given in (the platform link's frame): a sphere's or cylinder's lowest point
// (a cylinder standing on a face: that face's centre), a box's lowest corners, a mesh's lowest
// vertices (read by readMesh, mesh.hpp, then scaled). A mesh that cannot be read gives none.
[[nodiscard]] std::vector<Vec3> lowestPoints(const VisualGeometry& shape, const Pose& shapeFrame,
                                             double tolerance);

}  // namespace tipover::detail
