#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "tipover/app/explain.hpp"
#include "tipover/core/geometry.hpp"
#include "tipover/scene/scene.hpp"

namespace tipover::studio {

namespace {

// The resultant's arrow is drawn at most this long; the scale is the round number of N per
// 10 cm that keeps it so.
constexpr double kResultantLength = 0.6;  // m

constexpr float kAxisOverhang = 0.15f;  // m past each contact
constexpr float kLabelLift = 0.08f;     // m

// The smallest 1, 2 or 5 × 10^k at least `value` (positive).
double roundUp(double value) {
  const double decade = std::pow(10.0, std::floor(std::log10(value)));
  for (const double step : {1.0, 2.0, 5.0}) {
    if (step * decade >= value * (1.0 - 1e-12)) return step * decade;
  }
  return 10.0 * decade;
}

std::string newtons(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f N", value);
  return text;
}

}  // namespace

const ExplainColors& explainColors() {
  static const ExplainColors colors{
      .weight = {0.10f, 0.30f, 0.85f, 1.0f},
      .inertial = {0.95f, 0.45f, 0.0f, 1.0f},
      .resultant = {0.45f, 0.10f, 0.60f, 1.0f},
      .split = {0.0f, 0.58f, 0.58f, 1.0f},
      .lever = {0.08f, 0.08f, 0.10f, 1.0f},
      .criticalAxis = {0.0f, 0.62f, 0.95f, 1.0f},
  };
  return colors;
}

ExplainOverlay explainOverlay(const LoadedRobot& robot, const State& state, const Workspace& ws) {
  const Explanation e = explain(robot, state, ws);
  const Pose mInWorld = vehicleInWorld(state.slope, state.heading);
  auto toWorld = [&](const Vec3& inM) { return mInWorld.apply(inM).cast<float>().eval(); };

  ExplainOverlay overlay;
  overlay.newtonsPerTenCentimetres =
      roundUp(std::max(1.0, e.resultant.norm()) * 0.1 / kResultantLength);
  overlay.metresPerNewton = 0.1 / overlay.newtonsPerTenCentimetres;
  auto arrow = [&](const Vec3& at, const Vec3& force, const Color& color) {
    const Eigen::Vector3f from = toWorld(at);
    const Vec3 drawn = mInWorld.rotation * force * overlay.metresPerNewton;
    return SceneArrow{from, from + drawn.cast<float>(), force.norm(), color};
  };

  // Every body's weight and d'Alembert force at its COM (a tool wrench at the tool).
  for (const NamedLoad& named : e.loads) {
    const BodyLoad& load = named.load;
    if (load.mass > 0.0)
      overlay.weights.push_back(arrow(load.point, load.weight, explainColors().weight));
    const Vec3 other = load.inertialForce + load.toolForce;
    if (other.norm() * overlay.metresPerNewton > 1e-3)
      overlay.inertial.push_back(arrow(load.point, other, explainColors().inertial));
  }

  // The resultant through the COM, and the weight split by the ground.
  overlay.resultant = arrow(e.com, e.resultant, explainColors().resultant);
  overlay.weightAlongGround = arrow(e.com, e.weightAlongGround, explainColors().split);
  overlay.weightNormalToGround = arrow(e.com, e.weightNormalToGround, explainColors().split);

  // The critical axis and the lever arm from it to the resultant's line.
  overlay.axis = e.axis;
  overlay.axisFrom = toWorld(e.axisFrom);
  overlay.axisTo = toWorld(e.axisTo);
  overlay.leverOnAxis = toWorld(e.leverOnAxis);
  overlay.leverOnResultant = toWorld(e.leverOnResultant);
  overlay.leverArm = e.leverArm;

  char lever[48];
  std::snprintf(lever, sizeof lever, "lever arm %.3f m", e.leverArm);
  // The lever arm's label above its middle, off the line it names.
  const Eigen::Vector3f aboveLever = 0.5f * (overlay.leverOnAxis + overlay.leverOnResultant) +
                                     kLabelLift * Eigen::Vector3f::UnitZ();
  overlay.labels.push_back({aboveLever, lever, explainColors().lever});
  overlay.labels.push_back({overlay.resultant.to, "resultant " + newtons(e.resultant.norm()),
                            explainColors().resultant});
  if (e.weightAlongGround.norm() * overlay.metresPerNewton > 0.01) {
    overlay.labels.push_back({overlay.weightAlongGround.to,
                              "along the ground " + newtons(e.weightAlongGround.norm()),
                              explainColors().split});
  }
  overlay.sentence = explainSentence(robot.model, state, e);
  return overlay;
}

void addExplainLines(const ExplainOverlay& overlay, std::vector<SceneLine>& lines) {
  // The critical axis, wide and past its contacts so that it reads as a line to turn about.
  const Eigen::Vector3f along = (overlay.axisTo - overlay.axisFrom).normalized();
  lines.push_back({overlay.axisFrom - kAxisOverhang * along, overlay.axisTo + kAxisOverhang * along,
                   explainColors().criticalAxis, 7.0f});
  // The resultant's line of action through the COM to the lever arm's foot, and the lever arm.
  const SceneArrow& resultant = overlay.resultant;
  lines.push_back({resultant.from, overlay.leverOnResultant, explainColors().resultant, 1.5f});
  lines.push_back({overlay.leverOnAxis, overlay.leverOnResultant, explainColors().lever, 4.0f});
  for (const std::vector<SceneArrow>* arrows : {&overlay.weights, &overlay.inertial}) {
    for (const SceneArrow& a : *arrows) addArrow(lines, a.from, a.to - a.from, a.color, 2.5f);
  }
  for (const SceneArrow* a : {&overlay.weightAlongGround, &overlay.weightNormalToGround})
    addArrow(lines, a->from, a->to - a->from, a->color, 2.5f);
  addArrow(lines, resultant.from, resultant.to - resultant.from, resultant.color, 4.5f);
}

}  // namespace tipover::studio
