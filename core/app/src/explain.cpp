#include "tipover/app/explain.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "tipover/app/report_content.hpp"

namespace tipover {
namespace {

// Below this share of the weight's moment a term is too small to name in the sentence.
constexpr double kNegligibleShare = 0.01;

Vec3 planar(const Vec2& v) { return {v.x(), v.y(), 0.0}; }

// The moment about the axis of a body's weight alone, and of its d'Alembert force and couple.
double weightMoment(const Model& model, int axis, BodyLoad load) {
  load.inertialForce.setZero();
  load.couple.setZero();
  return momentAboutAxis(model, axis, load);
}
double inertiaMoment(const Model& model, int axis, BodyLoad load) {
  load.weight.setZero();
  return momentAboutAxis(model, axis, load);
}

std::string loadName(const LoadedRobot& robot, const BodyLoad& load) {
  const Model& model = robot.model;
  const auto toolLink = [&] { return model.tools()[static_cast<std::size_t>(load.index)].link; };
  switch (load.kind) {
    case BodyLoad::Kind::Platform:
      return model.platformLink().empty() ? "platform" : model.platformLink();
    case BodyLoad::Kind::ArmBody:
      for (const LinkDescription& link : robot.description.links) {
        if (link.body == load.index) return link.name;
      }
      return load.index == 0 ? model.armRootLink() : "body " + std::to_string(load.index);
    case BodyLoad::Kind::Payload:
      return "payload at " + toolLink();
    case BodyLoad::Kind::ToolWrench:
      return "tool force at " + toolLink();
  }
  return {};
}

// The common perpendicular of the axis line (p + t o, o unit) and the resultant's line
// (c + s u, u unit): its feet on each.
void leverArm(const Vec3& p, const Vec3& o, const Vec3& c, const Vec3& u, Explanation& e) {
  const Vec3 w0 = p - c;
  const double b = o.dot(u), d = o.dot(w0), f = u.dot(w0);
  const double denominator = 1.0 - b * b;
  // Parallel lines (F along the axis): any foot on the axis will do, take the one facing c.
  const double t = denominator > 1e-12 ? (b * f - d) / denominator : -d;
  const double s = f + b * t;
  e.leverOnAxis = p + t * o;
  e.leverOnResultant = c + s * u;
  e.leverArm = (e.leverOnResultant - e.leverOnAxis).norm();
}

// What the platform does, in a word for the sentence.
std::string platformWord(const State& state) {
  const PlatformMotion& m = state.platform;
  if (m.velocity.x() * m.acceleration.x() < 0.0) return "braking";
  if (m.acceleration.x() != 0.0 || m.acceleration.y() != 0.0) return "accelerating";
  if (m.velocity.z() != 0.0 || m.acceleration.z() != 0.0) return "turning";
  return "the platform's motion";
}

std::string newtonMetres(double value) { return reportNumber(value, 1) + " N·m"; }

}  // namespace

TomTerms tomTerms(const Model& model, const State& state, const Workspace& ws, int axis) {
  const std::vector<BodyLoad> full = bodyLoads(model, state, ws);

  // The same instant with the joints still: the d'Alembert loads the platform's motion alone
  // causes (Eqs. 15–18 carried up the arm, Eq. 33).
  State still = state;
  still.qd.setZero();
  still.qdd.setZero();
  Workspace stillWs = makeWorkspace(model);
  computeArmKinematics(model, still, stillWs);
  computeArmBaseWrench(model, still, stillWs);
  computePlatformLoads(model, still, stillWs);
  const std::vector<BodyLoad> platformOnly = bodyLoads(model, still, stillWs);

  TomTerms terms;
  terms.axis = axis;
  for (const BodyLoad& load : full) {
    if (load.kind == BodyLoad::Kind::ToolWrench) {
      terms.tool += momentAboutAxis(model, axis, load);
      continue;
    }
    (load.kind == BodyLoad::Kind::Payload ? terms.payload : terms.gravity) +=
        weightMoment(model, axis, load);
    terms.arm += inertiaMoment(model, axis, load);
  }
  // The platform's share of the d'Alembert loads moves from the arm's term to its own.
  for (const BodyLoad& load : platformOnly) {
    if (load.kind == BodyLoad::Kind::ToolWrench) continue;
    const double moment = inertiaMoment(model, axis, load);
    terms.platform += moment;
    terms.arm -= moment;
  }
  return terms;
}

Explanation explain(const LoadedRobot& robot, const State& state, const Workspace& ws) {
  const Model& model = robot.model;
  const Report& report = ws.report;
  Explanation e;
  for (const BodyLoad& load : bodyLoads(model, state, ws))
    e.loads.push_back({loadName(robot, load), load});

  // The applied loads reduced to the COM.
  e.resultant = report.appliedForce;
  e.com = report.com;
  e.couple = report.appliedMoment - report.com.cross(report.appliedForce);

  // The critical axis and the lever arm from it to the resultant's line (Eq. 30).
  const int n = model.axisCount();
  e.axis = report.tomMaxAxis;
  e.axisName = model.axisName(e.axis);
  e.axisFrom = planar(model.polygon()[static_cast<std::size_t>(e.axis)]);
  e.axisTo = planar(model.polygon()[static_cast<std::size_t>((e.axis + 1) % n)]);
  e.tom = report.tom[static_cast<std::size_t>(e.axis)];
  const Vec3 o = planar(model.axisDirections()[static_cast<std::size_t>(e.axis)]);
  const double forceNorm = e.resultant.norm();
  const Vec3 along = forceNorm > 0.0 ? Vec3(e.resultant / forceNorm) : Vec3(0.0, 0.0, -1.0);
  leverArm(e.axisFrom, o, e.com, along, e);
  e.forceAcrossAxis = (e.resultant - e.resultant.dot(o) * o).norm();
  e.forceMoment = o.dot((e.com - e.axisFrom).cross(e.resultant));
  e.coupleMoment = o.dot(e.couple);

  // The weight, payloads included, along and normal to the ground (z of frame M is its normal).
  e.weight = report.mass * ws.gravity;
  e.weightNormalToGround = Vec3(0.0, 0.0, e.weight.z());
  e.weightAlongGround = e.weight - e.weightNormalToGround;

  e.terms = tomTerms(model, state, ws, e.axis);
  return e;
}

std::string edgeWord(const Model& model, int axis) {
  const Vec2& o = model.axisDirections()[static_cast<std::size_t>(axis)];
  // The outward normal's bearing from x forward, counterclockwise, in eighths of a turn.
  const double bearing = std::atan2(-o.x(), o.y());
  const int octant = static_cast<int>(std::lround(bearing / (std::numbers::pi / 4.0)) + 8) % 8;
  static const char* const kWords[] = {"front", "front-left", "left",  "rear-left",
                                       "rear",  "rear-right", "right", "front-right"};
  return kWords[octant];
}

std::string explainSentence(const Model& model, const State& state, const Explanation& e) {
  const TomTerms& t = e.terms;
  std::string text = "The " + edgeWord(model, e.axis) + " edge (" + e.axisName + ") is critical, ";
  text +=
      e.tom <= 0.0 ? newtonMetres(-e.tom) + " from tipping" : "tipping by " + newtonMetres(e.tom);
  text += t.gravity <= 0.0 ? ": the weight holds it with " + newtonMetres(-t.gravity)
                           : ": the weight itself tips it by " + newtonMetres(t.gravity);

  // The other causes by size: those that load the edge use the margin, the others add to it.
  const double negligible = kNegligibleShare * std::max(1.0, std::abs(t.gravity));
  std::vector<std::pair<double, std::string>> causes{{t.platform, platformWord(state)},
                                                     {t.arm, "the arm's motion"},
                                                     {t.payload, "the payload"},
                                                     {t.tool, "the tool force"}};
  std::sort(causes.begin(), causes.end(),
            [](const auto& a, const auto& b) { return std::abs(a.first) > std::abs(b.first); });
  std::string loading, relieving;
  for (const auto& [moment, word] : causes) {
    if (std::abs(moment) < negligible) continue;
    const std::string amount = newtonMetres(std::abs(moment));
    if (moment > 0.0) {
      loading += loading.empty()
                     ? "; " + word + " uses " + amount + (t.gravity <= 0.0 ? " of that" : " more")
                     : ", " + word + " " + amount;
    } else {
      relieving += relieving.empty() ? "; " + word + " adds " + amount + " to the margin"
                                     : ", " + word + " " + amount;
    }
  }
  text += loading + relieving;
  text += ". The resultant of the weights and inertia forces passes " +
          reportNumber(e.leverArm, 3) + " m " + (e.forceMoment <= 0.0 ? "inside" : "outside") +
          " the edge.";
  return text;
}

}  // namespace tipover
