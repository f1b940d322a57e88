// Each body's share of the applied loads, one at a time: its weight and its d'Alembert force
// at its COM, its d'Alembert couple, and the environment's wrench at each tool. The recursive
// Newton–Euler of evaluate() (Eqs. 24–29) and the platform's loads (Eq. 33) sum exactly these;
// here they are kept apart so that a picture or a sentence can show who does what. Not on the
// hot path: evaluate() does not call it.
#pragma once

#include <vector>

#include "tipover/core/evaluate.hpp"

namespace tipover {

struct BodyLoad {
  // What acts: a body's gravity and inertia, a payload's, or the environment on a tool.
  enum class Kind { Platform, ArmBody, Payload, ToolWrench };
  Kind kind = Kind::Platform;
  // ArmBody: the workspace body (0 the arm root, k + 1 tree joint k's); Payload and
  // ToolWrench: the tool's index in Model::tools(); Platform: −1.
  int index = -1;
  double mass = 0.0;                  // kg; 0 for a tool wrench
  Vec3 point = Vec3::Zero();          // where the forces act (the COM, the tool origin), frame M, m
  Vec3 weight = Vec3::Zero();         // m g, frame M, N
  Vec3 inertialForce = Vec3::Zero();  // d'Alembert −m a_c (Eq. 11's a_c), frame M, N
  // The d'Alembert couple −(I ω̇ + ω × I ω) (Eq. 25), or the tool's environment moment, N·m.
  Vec3 couple = Vec3::Zero();
  Vec3 toolForce = Vec3::Zero();  // ToolWrench: the environment's force on the tool (Eq. 26), N

  [[nodiscard]] Vec3 force() const { return weight + inertialForce + toolForce; }
  // The load's moment about O_M, frame M.
  [[nodiscard]] Vec3 momentAboutOrigin() const { return couple + point.cross(force()); }
};

// The loads of every body with mass, every payload with mass and every tool wrench that is not
// zero, for the instant `ws` holds: it needs evaluate() (or computeArmKinematics, then
// computePlatformLoads, which needs computeArmBaseWrench) on `state`. Their forces sum to
// report.appliedForce, their moments about O_M to report.appliedMoment.
[[nodiscard]] std::vector<BodyLoad> bodyLoads(const Model& model, const State& state,
                                              const Workspace& ws);

// The moment of `load` about support-polygon axis `axis`, Eq. 30 applied to it alone:
// o_i · (n + (r − p_i) × f). The moments of all loads sum to the axis's TOM.
[[nodiscard]] double momentAboutAxis(const Model& model, int axis, const BodyLoad& load);

}  // namespace tipover
