// What the studio's Explain overlay draws and says, for one evaluated instant: each body's
// weight and d'Alembert force (body_loads.hpp), their resultant through the COM, the critical
// axis (TOM_max's), the lever arm from that axis to the resultant's line, the weight split
// along and normal to the ground, and the critical TOM split by cause (tomTerms). Qt-free; the
// scene turns it into arrows and lines, the view only draws them.
//
// Convention. The applied loads (Eq. 33's sum: every weight and d'Alembert load and the tool
// wrench) are reduced to the COM: the resultant force F = Σ f acting at the COM c, and the
// couple C = M_O − c × F left over (the d'Alembert couples, and the moment of the inertial
// forces about the COM). About axis i from p_i along o_i (Eq. 30):
//   TOM_i = o_i · ((c − p_i) × F) + o_i · C,
// the force's moment plus the couple's. The force's moment is ± (lever arm) × |F normal to the
// axis|, the lever arm being the common perpendicular of the axis and the resultant's line.
#pragma once

#include <string>
#include <vector>

#include "tipover/core/body_loads.hpp"
#include "tipover/loader/loader.hpp"

namespace tipover {

// The TOM about one axis split by cause, N·m; the five sum to the TOM exactly.
//   gravity: the weight of every body but the payloads;
//   platform: the d'Alembert loads of the bodies and payloads with the arm's joints still
//     (q̇ = q̈ = 0), that is, from the platform's velocity and acceleration (braking, turning);
//   arm: the rest of their d'Alembert loads, from the joints' rates and accelerations (with the
//     Coriolis cross terms of the platform's yaw rate and the joint rates);
//   payload: the payloads' weight;
//   tool: the environment's wrench on the tools.
// Where the TOM is linear in a cause, its term is TOM − TOM(re-evaluated without it): always
// for the tool wrench and gravity (TOM of the same pose at rest, unloaded); for the platform
// and the arm when the yaw rate ω_z is 0 (with ω_z ≠ 0 their sum is); for the payload at rest
// (a moving payload's d'Alembert force, mass × acceleration, counts as platform or arm).
// docs/theory.md.
struct TomTerms {
  int axis = 0;
  double gravity = 0.0;
  double platform = 0.0;
  double arm = 0.0;
  double payload = 0.0;
  double tool = 0.0;
  [[nodiscard]] double total() const { return gravity + platform + arm + payload + tool; }
};

// The terms about `axis` for `state`; `ws` holds evaluate() of it (its kinematics and platform
// loads). Evaluates the state again with the joints still, in its own workspace.
[[nodiscard]] TomTerms tomTerms(const Model& model, const State& state, const Workspace& ws,
                                int axis);

// One load of the picture, named for a reader: "platform", a link's name, "payload at tool0",
// "tool force at tool0".
struct NamedLoad {
  std::string name;
  BodyLoad load;
};

struct Explanation {
  std::vector<NamedLoad> loads;

  // The resultant: F at the COM and the couple C, frame M (the convention above).
  Vec3 resultant = Vec3::Zero();  // N, report.appliedForce
  Vec3 com = Vec3::Zero();        // m, report.com
  Vec3 couple = Vec3::Zero();     // N·m

  // The critical axis: TOM_max's, from polygon vertex `axis` to the next, frame M.
  int axis = 0;
  std::string axisName;  // "TOA23"
  Vec3 axisFrom = Vec3::Zero();
  Vec3 axisTo = Vec3::Zero();
  double tom = 0.0;  // its TOM, N·m

  // The lever arm: from `leverOnAxis` (on the axis line) to `leverOnResultant` (on the
  // resultant's line through the COM), perpendicular to both; frame M, m.
  Vec3 leverOnAxis = Vec3::Zero();
  Vec3 leverOnResultant = Vec3::Zero();
  double leverArm = 0.0;         // m
  double forceAcrossAxis = 0.0;  // |F| normal to the axis, N
  double forceMoment = 0.0;  // o · ((c − p) × F), N·m; |forceMoment| = leverArm · forceAcrossAxis
  double coupleMoment = 0.0;  // o · C, N·m; forceMoment + coupleMoment = tom

  // The whole robot's weight m g (payloads included) and its split by the ground, frame M, N:
  // along the ground (what pulls downhill on a slope) and normal to it.
  Vec3 weight = Vec3::Zero();
  Vec3 weightAlongGround = Vec3::Zero();
  Vec3 weightNormalToGround = Vec3::Zero();

  TomTerms terms;
};

// The explanation of `state` of `robot`; `ws` holds evaluate() of it.
[[nodiscard]] Explanation explain(const LoadedRobot& robot, const State& state,
                                  const Workspace& ws);

// Which edge of the platform an axis is, by its outward normal in frame M: "front", "rear",
// "left", "right", "front-left", ...
[[nodiscard]] std::string edgeWord(const Model& model, int axis);

// The plain-language sentence under the view, from the terms: which axis is critical and how
// far from tipping, what holds it (the weight) and what uses the margin (braking, the arm's
// motion, the payload, the tool force), and where the resultant passes. Numbers in N·m with one
// decimal, as the 3D labels print them.
[[nodiscard]] std::string explainSentence(const Model& model, const State& state,
                                          const Explanation& explanation);

}  // namespace tipover
