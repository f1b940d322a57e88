// The base plate (sizing it from the root's geometry) and loadRobot, which stands a robot on
// one when asked.
#include "tipover/loader/base_plate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "loader_internal.hpp"
#include "tipover/loader/mesh.hpp"

namespace tipover {
namespace {

constexpr double kMinimumSide = 0.2;     // m
constexpr double kSideStep = 0.01;       // m: sides are rounded up to whole centimetres
constexpr double kRoundingSlack = 1e-6;  // in steps: 0.4000000001 m stays 0.40 m
constexpr double kHeightStep = 1e-6;  // m: mesh vertices are floats, the height is kept to the µm
constexpr int kPlatformBody = -1;
constexpr int kArmRootBody = 0;

// The x–y–z bounding box of points in the platform link frame.
struct Bounds {
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());

  void add(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  [[nodiscard]] bool empty() const { return !(min.x() <= max.x()); }
};

void addMesh(const VisualGeometry& visual, const Pose& placed, Bounds& bounds) {
  std::string ignored;  // an unreadable mesh adds no geometry (the loader warned of a missing one)
  const std::optional<MeshData> mesh = readMesh(visual.meshPath, ignored);
  if (!mesh) return;
  const std::vector<float>& vertices = mesh->vertices;
  for (std::size_t v = 0; v < vertices.size(); v += MeshData::kFloatsPerVertex) {
    const Vec3 p(vertices[v], vertices[v + 1], vertices[v + 2]);
    bounds.add(placed.apply(visual.meshScale.cwiseProduct(p)));
  }
}

// Adds one visual's exact bounding box, the visual placed by `linkInPlatform`.
void addVisual(const VisualGeometry& visual, const Pose& linkInPlatform, Bounds& bounds) {
  const Pose placed = linkInPlatform.compose(visual.origin);
  switch (visual.kind) {
    case VisualGeometry::Kind::Box:
      for (int corner = 0; corner < 8; ++corner) {
        const Vec3 sign((corner & 1) ? 0.5 : -0.5, (corner & 2) ? 0.5 : -0.5,
                        (corner & 4) ? 0.5 : -0.5);
        bounds.add(placed.apply(sign.cwiseProduct(visual.size)));
      }
      break;
    case VisualGeometry::Kind::Cylinder: {
      // Per axis: half the length along the cylinder's axis plus the radius across it.
      const Vec3 axis = placed.rotation.col(2);
      Vec3 half;
      for (int k = 0; k < 3; ++k) {
        half[k] = 0.5 * visual.length * std::abs(axis[k]) +
                  visual.radius * std::sqrt(std::max(0.0, 1.0 - axis[k] * axis[k]));
      }
      bounds.add(placed.translation - half);
      bounds.add(placed.translation + half);
      break;
    }
    case VisualGeometry::Kind::Sphere:
      bounds.add(placed.translation - Vec3::Constant(visual.radius));
      bounds.add(placed.translation + Vec3::Constant(visual.radius));
      break;
    case VisualGeometry::Kind::Mesh:
      if (!visual.meshPath.empty()) addMesh(visual, placed, bounds);
      break;
  }
}

// A side that holds [−reach, reach]: at least the minimum, rounded up to whole centimetres.
double plateSide(double reach) {
  const double steps = std::ceil(2.0 * reach / kSideStep - kRoundingSlack);
  return std::max(kMinimumSide, steps * kSideStep);
}

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", value);
  return text;
}

// The robot built in memory on a stand-in square, frame M on the platform link frame: enough
// to read its description.
LoadedRobot standInRobot(const detail::UrdfRobot& robot, std::optional<detail::Profile> profile) {
  if (!profile) profile.emplace().file = robot.file;
  profile->supportPolygon = std::vector<Vec3>{{1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {-1, -1, 0}};
  profile->frameM = Pose{};
  return detail::buildRobot(robot, std::move(profile), {}, robot.file, "");
}

}  // namespace

std::string detail::standOnPlate(const UrdfRobot& robot, std::optional<Profile>& profile,
                                 const BasePlateRequest& request) {
  if (profile && (profile->wheels || profile->supportPolygon)) {
    throw ModelError(ErrorKind::Structure, profile->file,
                     profile->wheels ? "wheels" : "support_polygon",
                     "give either a base plate or the robot's ground contacts, not both");
  }
  BasePlate plate = basePlateFor(standInRobot(robot, profile));
  if (request.width) plate.width = *request.width;
  if (request.depth) plate.depth = *request.depth;
  if (!profile) profile.emplace().file = robot.file;
  profile->supportPolygon = plateCorners(plate);
  return "base plate: " + number(plate.width) + " × " + number(plate.depth) +
         " m at z = " + number(plate.height) + " m under '" +
         robot.links[static_cast<std::size_t>(robot.root)].name + "'" +
         (request.width && request.depth ? "" : ", sized from its geometry");
}

BasePlate basePlateFor(const LoadedRobot& robot) {
  const Model& model = robot.model;
  // Platform links are placed in frame M, the arm root's links in its own frame.
  const Pose armRootInM{model.armRootRotation(), model.originR()};
  Bounds bounds;
  for (const LinkDescription& link : robot.description.links) {
    if (link.body != kPlatformBody && link.body != kArmRootBody) continue;
    const Pose linkInM =
        link.body == kPlatformBody ? link.poseInBody : armRootInM.compose(link.poseInBody);
    const Pose linkInPlatform = model.platformToM().compose(linkInM);
    for (const VisualGeometry& visual : link.visuals) addVisual(visual, linkInPlatform, bounds);
  }
  if (bounds.empty()) return {};
  BasePlate plate;
  plate.width = plateSide(std::max(std::abs(bounds.min.x()), std::abs(bounds.max.x())));
  plate.depth = plateSide(std::max(std::abs(bounds.min.y()), std::abs(bounds.max.y())));
  plate.height = std::round(bounds.min.z() / kHeightStep) * kHeightStep + 0.0;  // + 0.0: no −0
  return plate;
}

BasePlate suggestBasePlate(const LoadOptions& options) {
  std::vector<LoadWarning> warnings;
  const detail::UrdfRobot robot = detail::readUrdf(options, warnings);
  return basePlateFor(standInRobot(robot, std::nullopt));
}

std::vector<Vec3> plateCorners(const BasePlate& plate) {
  const double x = 0.5 * plate.width;
  const double y = 0.5 * plate.depth;
  return {
      {x, -y, plate.height}, {x, y, plate.height}, {-x, y, plate.height}, {-x, -y, plate.height}};
}

std::string plateProfileJson(const BasePlate& plate) {
  return "{\n  \"base_plate\": {\"width\": " + number(plate.width) +
         ", \"depth\": " + number(plate.depth) + "}\n}\n";
}

}  // namespace tipover
