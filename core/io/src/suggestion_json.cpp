#include "tipover/io/suggestion_json.hpp"

#include "readable_json.hpp"
#include "tipover/io/session_json.hpp"

namespace tipover {
namespace {

Json array(const Eigen::VectorXd& values) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < values.size(); ++i) out.push_back(values[i]);
  return out;
}

Json array(const Vec3& values) { return Json::array({values[0], values[1], values[2]}); }

// A state as the state file spells it (stateJson, the session's writer).
Json stateValue(const State& state) { return Json::parse(stateJson(state)); }

Json prediction(double sigma, double tomMax) { return {{"sigma", sigma}, {"tom_max", tomMax}}; }

}  // namespace

std::string suggestionJson(const Parameters& parameters, const AvoidanceWorkspace& ws,
                           const RecoveryPlan& recovery, const State& reached) {
  const Suggestion& s = ws.suggestion;
  Json out;
  out["status"] = toString(s.status);
  out["status_reason"] = toString(s.statusReason);
  out["action"] = toString(s.action);
  out["reason"] = toString(s.reason);
  out["scheme"] = static_cast<int>(parameters.scheme);
  out["sequential"] = parameters.sequential;
  out["step_scale"] = s.stepScale;
  out["sigma"] = s.sigma;
  out["tom_max"] = s.tomMax;
  out["command"] = {{"joint_rates_change", array(s.jointRates)},
                    {"joint_rates", array(ws.next.qd)},
                    {"platform_velocity_change", array(s.platformVelocityChange)},
                    {"platform_velocity", array(ws.next.platform.velocity)}};
  out["next_state"] = stateValue(ws.next);
  out["next_state_without"] = stateValue(ws.without);
  out["predicted"] = prediction(s.expectedSigma, s.expectedTomMax);
  out["predicted_without"] = prediction(s.withoutSigma, s.withoutTomMax);
  out["horizon"] = {{"seconds", parameters.horizon},
                    {"tom_max", s.horizonTomMax},
                    {"sigma", s.horizonSigma},
                    {"tom_max_without", s.horizonTomMaxWithout},
                    {"sigma_without", s.horizonSigmaWithout}};
  if (recovery.needed) {
    out["recovery"] = {{"reaches_safe", recovery.reachesSafe},
                       {"time", recovery.time},
                       {"tom_max", recovery.tomMax},
                       {"peak_tom_max", recovery.peakTomMax},
                       {"deceleration_fraction", recovery.decelerationFraction},
                       {"target_acceleration", array(recovery.targetAcceleration)},
                       {"arm_fraction", recovery.armFraction},
                       {"joint_rates", array(recovery.jointRates)},
                       {"state", stateValue(reached)}};
  }
  return readableJson(out);
}

}  // namespace tipover
