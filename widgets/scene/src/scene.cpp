#include "tipover/scene/scene.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tipover::studio {

namespace {

const Color kWrenchForceColor(0.1f, 0.45f, 1.0f, 1.0f);
const Color kWrenchMomentColor(0.6f, 0.2f, 0.95f, 1.0f);
const Color kPlumbColor(0.1f, 0.1f, 0.12f, 1.0f);

Eigen::Matrix4f toMatrix(const Pose& pose) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.topLeftCorner<3, 3>() = pose.rotation.cast<float>();
  m.topRightCorner<3, 1>() = pose.translation.cast<float>();
  return m;
}

Eigen::Matrix4f scaling(const Eigen::Vector3f& s) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.diagonal().head<3>() = s;
  return m;
}

// "TOA12 −413.0 N·m": the axis's name and its TOM.
std::string formatTom(const std::string& axis, double tom) {
  char text[32];
  std::snprintf(text, sizeof text, " %.1f N·m", tom);
  return axis + text;
}

// The shape one URDF visual becomes, placed by `linkInWorld`.
SceneShape shapeOf(const VisualGeometry& visual, const Eigen::Matrix4f& linkInWorld) {
  SceneShape shape;
  shape.color = visual.rgba.cast<float>();
  const Eigen::Matrix4f placed = linkInWorld * toMatrix(visual.origin);
  switch (visual.kind) {
    case VisualGeometry::Kind::Box:
      shape.kind = SceneShape::Kind::Box;
      shape.transform = placed * scaling(visual.size.cast<float>());
      break;
    case VisualGeometry::Kind::Cylinder: {
      const auto r = static_cast<float>(visual.radius);
      shape.kind = SceneShape::Kind::Cylinder;
      shape.transform = placed * scaling({r, r, static_cast<float>(visual.length)});
      break;
    }
    case VisualGeometry::Kind::Sphere: {
      const auto r = static_cast<float>(visual.radius);
      shape.kind = SceneShape::Kind::Sphere;
      shape.transform = placed * scaling({r, r, r});
      break;
    }
    case VisualGeometry::Kind::Mesh:
      shape.kind = SceneShape::Kind::Mesh;
      shape.transform = placed * scaling(visual.meshScale.cast<float>());
      shape.meshPath = visual.meshPath;
      shape.meshUri = visual.meshUri;
      break;
  }
  return shape;
}

}  // namespace

void addArrow(std::vector<SceneLine>& lines, const Eigen::Vector3f& from,
              const Eigen::Vector3f& vector, const Color& color, float width) {
  const float length = vector.norm();
  if (length < 1e-4f) return;
  const Eigen::Vector3f to = from + vector;
  const Eigen::Vector3f direction = vector / length;
  Eigen::Vector3f side = direction.cross(Eigen::Vector3f::UnitZ());
  if (side.norm() < 1e-3f) side = direction.cross(Eigen::Vector3f::UnitX());
  side.normalize();
  const float barb = std::min(0.05f, 0.3f * length);
  lines.push_back({from, to, color, width});
  lines.push_back({to, to - barb * direction + 0.5f * barb * side, color, width});
  lines.push_back({to, to - barb * direction - 0.5f * barb * side, color, width});
}

Color axisColor(AxisState state) {
  switch (state) {
    case AxisState::Safe:
      return {0.13f, 0.70f, 0.25f, 1.0f};
    case AxisState::TriggerBand:
      return {1.0f, 0.70f, 0.0f, 1.0f};
    case AxisState::PastTom1:
      return {0.90f, 0.10f, 0.10f, 1.0f};
  }
  return {1, 1, 1, 1};
}

const char* toString(AxisState state) {
  switch (state) {
    case AxisState::Safe:
      return "safe (below TOM_2)";
    case AxisState::TriggerBand:
      return "in the trigger band (TOM_2 to TOM_1)";
    case AxisState::PastTom1:
      return "past TOM_1";
  }
  return "";
}

namespace {

// The map's cells on the ground plane (z_M = 0), as quads in W.
void addGroundMap(const GroundMap& map, const Pose& mInWorld, Scene& scene) {
  const Eigen::Vector2d half = 0.5 * map.cellSize;
  for (std::size_t k = 0; k < map.centres.size() && k < map.colors.size(); ++k) {
    const Eigen::Vector2d& c = map.centres[k];
    for (const Eigen::Vector2d& corner :
         {Eigen::Vector2d(c - half), Eigen::Vector2d(c.x() + half.x(), c.y() - half.y()),
          Eigen::Vector2d(c + half), Eigen::Vector2d(c.x() - half.x(), c.y() + half.y())})
      scene.groundMapCorners.push_back(
          mInWorld.apply(Vec3(corner.x(), corner.y(), 0.0)).cast<float>());
    scene.groundMapColors.push_back(map.colors[k]);
  }
}

}  // namespace

Scene buildScene(const LoadedRobot& robot, const Parameters& parameters, const State& state,
                 const Workspace& ws, const SceneOptions& options) {
  const Model& model = robot.model;
  const Report& report = ws.report;
  const Pose mInWorld = vehicleInWorld(state.slope, state.heading);
  const Eigen::Matrix4f mToWorld = toMatrix(mInWorld);
  auto toWorld = [&](const Vec3& pointInM) {
    return mInWorld.apply(pointInM).cast<float>().eval();
  };

  Scene scene;

  // Robot visuals: a platform link's pose is in frame M, an arm link's in its body's frame.
  Eigen::Vector3f boundsMin = Eigen::Vector3f::Constant(1e9f);
  Eigen::Vector3f boundsMax = Eigen::Vector3f::Constant(-1e9f);
  for (const LinkDescription& link : robot.description.links) {
    const Pose linkInM =
        link.body < 0 ? link.poseInBody : ws.linkPose[link.body].compose(link.poseInBody);
    const Eigen::Matrix4f linkInWorld = mToWorld * toMatrix(linkInM);
    for (const VisualGeometry& visual : link.visuals) {
      SceneShape shape = shapeOf(visual, linkInWorld);
      shape.link = link.name;
      const Eigen::Vector3f at = shape.transform.topRightCorner<3, 1>();
      boundsMin = boundsMin.cwiseMin(at);
      boundsMax = boundsMax.cwiseMax(at);
      scene.shapes.push_back(std::move(shape));
    }
  }

  // The ground plane S and the support polygon on it, each axis coloured by its TOM.
  scene.ground = toMatrix(vehicleInWorld(state.slope, 0.0));
  const int n = model.axisCount();
  for (int i = 0; i < n; ++i) {
    const Vec2& vertex = model.polygon()[i];
    scene.polygon.push_back(toWorld(Vec3(vertex.x(), vertex.y(), 0.0)));
    boundsMin = boundsMin.cwiseMin(scene.polygon.back());
    boundsMax = boundsMax.cwiseMax(scene.polygon.back());
  }
  for (int i = 0; i < n && i < static_cast<int>(report.tom.size()); ++i) {
    const AxisState stateOfAxis = marginBand(report.tom[i], parameters.margins);
    scene.axisStates.push_back(stateOfAxis);
    scene.axisColors.push_back(axisColor(stateOfAxis));
    const Vec2 middle = 0.5 * (model.polygon()[i] + model.polygon()[(i + 1) % n]);
    const Vec2 outward = Vec2(model.axisDirections()[i].y(), -model.axisDirections()[i].x());
    const Vec2 labelAt = middle + 0.08 * outward;
    scene.labels.push_back({toWorld(Vec3(labelAt.x(), labelAt.y(), 0.0)),
                            formatTom(model.axisName(i), report.tom[i]), axisColor(stateOfAxis)});
  }

  // COM, its plumb line along gravity to the ground, and the ZMP.
  scene.com = toWorld(report.com);
  const Vec3 down = mInWorld.rotation.transpose() * Vec3(0.0, 0.0, -1.0);  // −z_W in M
  const double reach = down.z() < -1e-9 ? -report.com.z() / down.z() : 0.0;
  scene.comOnGround = toWorld(report.com + reach * down);
  scene.lines.push_back({scene.com, scene.comOnGround, kPlumbColor, 2.0f});
  scene.zmp = toWorld(Vec3(report.zmp.x(), report.zmp.y(), 0.0));

  // The arm's wrench on the platform at O_R (frame R is parallel to M).
  if (options.showWrench) {
    const Eigen::Vector3f originR = toWorld(model.originR());
    const Mat3 rToWorld = mInWorld.rotation;
    addArrow(scene.lines, originR, (rToWorld * report.baseForce * options.forceScale).cast<float>(),
             kWrenchForceColor);
    addArrow(scene.lines, originR,
             (rToWorld * report.baseMoment * options.momentScale).cast<float>(),
             kWrenchMomentColor);
  }

  if (options.groundMap) addGroundMap(*options.groundMap, mInWorld, scene);
  if (options.explain) {
    scene.explain = explainOverlay(robot, state, ws);
    addExplainLines(*scene.explain, scene.lines);
  }

  scene.boundsCenter = 0.5f * (boundsMin + boundsMax);
  scene.boundsRadius = std::max(0.3f, 0.5f * (boundsMax - boundsMin).norm() + 0.15f);
  scene.groundHalfSize = std::max(1.5f, 2.5f * scene.boundsRadius);
  return scene;
}

}  // namespace tipover::studio
