// A way out at "stop" (issue 9): when TOM_max is past TOM_1 or traction is lacking, the
// platform's deceleration and the arm's motion that bring TOM_max below TOM_1 soonest, within
// the limits, or plainly that nothing within them does, with the best that can. Frames, units
// and the (model, parameters, state, workspace) form as in avoidance.hpp; docs/theory.md,
// "The recovery at stop", gives the choices.
#pragma once

#include <Eigen/Core>

#include "tipover/core/avoidance.hpp"

namespace tipover {

struct RecoveryPlan {
  bool needed = false;       // the state's status is Stop (otherwise nothing below is set)
  bool reachesSafe = false;  // TOM_max falls below TOM_1, traction enough, within the limits,
  // and stays below to the horizon's end. reachesSafe: the first time from which it does and
  // TOM_max then; otherwise (the plan whose highest TOM_max is lowest) when its lowest
  // TOM_max comes and it.
  double time = 0.0;                       // s from the state
  double tomMax = 0.0;                     // N·m
  double peakTomMax = 0.0;                 // the highest TOM_max along the whole horizon, N·m
  double decelerationFraction = 0.0;       // of Parameters::platformAccelerationLimit
  Vec3 targetAcceleration = Vec3::Zero();  // ξ̇ the platform goes to (jerk-limited), opposing ξ
  double armFraction = 0.0;                // of the joint-rate limits, along −∂σ/∂q
  Eigen::VectorXd jointRates;              // the arm's commanded rates, reached in kArmRampTime
};

// How long the arm takes to reach its recovery rates (linearly), s.
inline constexpr double kArmRampTime = 0.1;
// How far the recovery looks, s, and how often it evaluates the plan.
inline constexpr double kRecoveryHorizon = 2.0;
inline constexpr double kRecoverySampleTime = 0.01;

struct RecoveryWorkspace {
  AvoidanceWorkspace avoidance;  // σ's gradient at the state
  State sample;                  // a state along a candidate
  Eigen::VectorXd direction;     // −∂σ/∂q scaled to the rate limits
  RecoveryPlan candidate;
  RecoveryPlan plan;
};

[[nodiscard]] RecoveryWorkspace makeRecoveryWorkspace(const Model& model);

// The recovery for `state` (ws.plan). Candidates: the platform going, at the jerk limit, to a
// deceleration of 0, ¼, ½, ¾ or all of its acceleration limit on the axes the step may change
// (Parameters::platformStepAxes; the others keep their velocity), clamped at standstill (it
// never reverses through zero speed); the arm at 0, ¼, ½ or all of its rate limits along
// −∂σ/∂q (towards least σ), reached in kArmRampTime, held within the position limits. Each is
// evaluated every kRecoverySampleTime over kRecoveryHorizon; the one below TOM_1 soonest
// (then with the lower TOM_max) is kept.
const RecoveryPlan& planRecovery(const Model& model, const Parameters& parameters,
                                 const State& state, RecoveryWorkspace& ws);

// The state at `time` along `plan` from `state` (out sized for the model): what the plan
// predicts, for evaluate().
void recoveryStateAt(const Model& model, const Parameters& parameters, const State& state,
                     const RecoveryPlan& plan, double time, State& out);

}  // namespace tipover
