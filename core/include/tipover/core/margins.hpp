// Margins of a state in the user's units: how far one quantity may change, all else held,
// before TOM_max reaches TOM_2 (avoidance starts), TOM_1 (stop) and 0 (tipping), and the
// axis that limits each. docs/theory.md, "Margins in the user's units", says what is held
// and why every margin is an exact closed form.
//
// computeMargins takes what evaluate takes and allocates nothing once the workspace is made
// by makeMarginWorkspace(model, options). SI units and radians throughout.
#pragma once

#include <array>
#include <vector>

#include "tipover/core/evaluate.hpp"
#include "tipover/core/model.hpp"
#include "tipover/core/state.hpp"

namespace tipover {

// The three thresholds, in this order in every MarginSet: TOM_2, TOM_1, 0.
enum class MarginThreshold { Avoidance, Stop, Tipping };
inline constexpr int kMarginThresholdCount = 3;
[[nodiscard]] const char* toString(MarginThreshold threshold);  // "avoidance", "stop", "tipping"

enum class MarginStatus {
  Bounded,        // the threshold is reached: change, value and axis are set
  Unbounded,      // no change within the search range reaches it
  AlreadyPassed,  // TOM_max is at or past the threshold before any change
  Undefined,      // the margin means nothing here (a turning radius at zero speed)
};
[[nodiscard]] const char* toString(MarginStatus status);  // "bounded", "unbounded", ...

struct Margin {
  MarginStatus status = MarginStatus::Unbounded;
  double change = 0.0;  // how far the quantity may change, >= 0 (Bounded only)
  double value = 0.0;   // the quantity's value where TOM_max reaches the threshold (Bounded only)
  int axis = -1;        // the axis whose TOM reaches it (Bounded only)
};
using MarginSet = std::array<Margin, kMarginThresholdCount>;

struct MarginOptions {
  // The direction of the added tool force: the force the environment applies to the tool, at
  // the tool link's origin, in frame M (any non-zero vector; its direction is used).
  Vec3 toolForceDirection = -Vec3::UnitZ();
  int headingCount = 72;  // headings of the slope curve, 360° / headingCount apart from 0
  // Search ranges: a margin is Unbounded when the threshold is not reached within them.
  double payloadRange = 1e4;       // kg added
  double toolForceRange = 1e5;     // N added
  double accelerationRange = 100;  // m/s² either way
  double yawRateRange = 100;       // rad/s either way
  // The slope's range is 0 to 90°.
};

struct Margins {
  std::array<double, kMarginThresholdCount> thresholds{};  // TOM_2, TOM_1, 0 (N·m)
  double tomMax = 0.0;                                     // of the state itself
  int tomMaxAxis = 0;

  MarginSet payloadMass;  // kg added at the payload's COM; value: the payload mass
  // The same at tools 1.. of Model::tools() (the first tool's is payloadMass), one each.
  std::vector<MarginSet> otherPayloadMass;
  MarginSet toolForce;             // N added along the direction; value: the force along it
  MarginSet accelerationForward;   // increase of dv_x/dt (m/s²); value: dv_x/dt
  MarginSet accelerationBackward;  // decrease of dv_x/dt; value: dv_x/dt
  MarginSet accelerationLeft;      // increase of dv_y/dt; value: dv_y/dt
  MarginSet accelerationRight;     // decrease of dv_y/dt; value: dv_y/dt
  MarginSet yawRateLeft;           // increase of ω_z (counterclockwise), rad/s; value: ω_z
  MarginSet yawRateRight;          // decrease of ω_z (clockwise); value: ω_z
  // The smallest path radius of O_M at the current speed, turning left (ω_z > 0) or right,
  // from straight driving (ω_z = 0): change = value = the radius (m).
  MarginSet turningRadiusLeft;
  MarginSet turningRadiusRight;
  // Steepening at the current heading from the current slope (rad); value: the slope.
  MarginSet slopeAtHeading;
  // The slope curve: at heading slopeHeadings[k] (rad), the slope from flat ground that brings
  // TOM_max to each threshold: change = value = that slope (rad).
  std::vector<double> slopeHeadings;
  std::vector<MarginSet> slopeByHeading;
  // The smallest of those slopes over every heading (not only the sampled ones), and its
  // heading in [0, 2π).
  MarginSet worstSlope;
  std::array<double, kMarginThresholdCount> worstHeading{};
};

// c0 + c1 x + c2 x²: the TOM of one axis along one quantity.
struct AxisPolynomial {
  double c0 = 0.0, c1 = 0.0, c2 = 0.0;
};

// Buffers of computeMargins, sized once for a model and the options' heading count.
struct MarginWorkspace {
  Workspace evaluation;
  State probe;                                // the state moved along one quantity
  std::vector<double> tom;                    // TOM per axis of the state itself
  std::vector<double> probeTom;               // TOM per axis of a probe
  std::vector<AxisPolynomial> polynomial;     // per axis, along the quantity at hand
  std::vector<Eigen::Vector4d> gravityProbe;  // per axis, TOM at the four gravity probes
  std::vector<Eigen::Vector4d> gravityFit;    // per axis [a, B]: TOM = a + B · g_M
  std::vector<Vec2> headingDirection;         // [cos φ_k, sin φ_k] of the slope curve
  Margins margins;
};

[[nodiscard]] MarginWorkspace makeMarginWorkspace(const Model& model, const MarginOptions& options);

// All margins of `state` (a valid state, see validateState), against the margins of
// `parameters`. Throws std::invalid_argument when
// the workspace or the state was made for another model, the workspace for another heading
// count, or the tool force direction is zero or not finite.
const Margins& computeMargins(const Model& model, const Parameters& parameters, const State& state,
                              const MarginOptions& options, MarginWorkspace& ws);

}  // namespace tipover
