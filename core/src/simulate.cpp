#include "tipover/core/simulate.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "halfspace_projection.hpp"
#include "scenario_steps.hpp"
#include "tipover/core/rate_solver.hpp"

namespace tipover {
namespace {

// The shaping of the avoidance's joint acceleration (Simulator::shapeAcceleration): its
// bound per joint (rad/s², m/s²; the rate limit of 2 rad/s is reached in 0.2 s), the probe
// of ∂TOM/∂a (TOM is affine in q̈; the probe's rate change, a·Δt = 1e-3 rad/s, is too small
// for the velocity terms' curvature to show), how far below the bound the first-order
// solution aims (N·m: the velocity terms of a·Δt ≈ 0.01 rad/s are ~1e-5 N·m; for σ, a
// fraction of it), the projection's sweeps and the line search's halvings.
constexpr double kShapingAccelerationLimit = 10.0;
constexpr double kShapingProbe = 1.0;
constexpr double kShapingMargin = 1e-3;
constexpr double kShapingSigmaMargin = 1e-4;  // of σ
constexpr int kShapingSweeps = 10;
constexpr int kShapingHalvings = 8;
// How hard a joint brakes as it nears a position limit (rad/s², m/s²): no harder than the
// shaping may accelerate it, so reaching a limit adds no larger d'Alembert load than the
// avoidance's own steps (without it, a joint at its rate limit stopped within two periods,
// ~1,400 rad/s², and its load alone set a "stop").
constexpr double kLimitBrakingAcceleration = kShapingAccelerationLimit;

// The largest rate towards a limit `distance` away from which braking by a·Δt per period
// stops on it, within one period of the limit braking by less. In units of a·Δt the rate
// m = n + f (0 <= f < 1) covers (n+1)(n/2 + f)·a·Δt² over the periods m, m−1, …, f, so the
// next period's rate is m − 1 exactly, and the last one, f, ends on the limit.
double stoppingRate(double distance, double deceleration, double dt) {
  if (std::isinf(distance)) return distance;  // no limit (a continuous joint)
  const double x = std::max(distance, 0.0) / (deceleration * dt * dt);
  const double n = std::floor(0.5 * (std::sqrt(1.0 + 8.0 * x) - 1.0));  // n(n+1)/2 <= x
  return deceleration * dt * (n + x / (n + 1.0) - 0.5 * n);
}

// The scenario's joint trajectory as positions in time, with the initial q as a waypoint at 0.
class JointTrajectory {
 public:
  JointTrajectory(const Eigen::VectorXd& initial, const ArmTask& task)
      : initial_(initial), task_(task) {}

  // q_d(t) into `q` (sized for the arm).
  void position(double time, Eigen::VectorXd& q) const {
    const std::vector<JointWaypoint>& waypoints = task_.waypoints;
    double startTime = 0.0;
    const Eigen::VectorXd* start = &initial_;
    for (const JointWaypoint& waypoint : waypoints) {
      if (time < waypoint.time) {
        const double s = (time - startTime) / (waypoint.time - startTime);
        const double w =
            task_.interpolation == JointInterpolation::Linear ? s : s * s * (3.0 - 2.0 * s);
        q = *start + w * (waypoint.q - *start);
        return;
      }
      startTime = waypoint.time;
      start = &waypoint.q;
    }
    q = *start;
  }

 private:
  const Eigen::VectorXd& initial_;
  const ArmTask& task_;
};

// The closed loop of one scenario; every buffer is sized in the constructor.
class Simulator {
 public:
  Simulator(const Model& model, const Scenario& scenario, SimulationHistory& history)
      : model_(model),
        scenario_(scenario),
        history_(history),
        parameters_(scenario.parameters),
        dt_(parameters_.period),
        steps_(stepCount(scenario)),
        n_(model.jointCount()),
        trajectory_(scenario.initial.q, scenario.arm),
        evaluation_(makeWorkspace(model)),
        avoidance_(makeAvoidanceWorkspace(model)),
        rateSolver_(model.jointCount()),
        jacobian_(3, model.jointCount()),
        projection_(model.jointCount(), model.axisCount() + 1),
        boundRows_(Eigen::MatrixXd::Zero(model.axisCount() + 1, model.jointCount())) {
    record_ = scenario.initial;
    record_.qd.setZero(n_);
    record_.qdd.setZero(n_);
    record_.platform = PlatformMotion{};
    probe_ = record_;
    for (Eigen::VectorXd* v :
         {&q_, &rate_, &previousRate_, &nominal_, &previousNominal_, &preferred_, &lower_, &upper_,
          &desiredNext_, &zero_, &avoidanceTarget_, &avoidanceRate_, &avoidanceOffset_,
          &wantedAcceleration_, &acceleration_, &probeRate_}) {
      v->setZero(n_);
    }
    heldValues_.setZero(model.axisCount() + 1);
    boundRoom_.setZero(model.axisCount() + 1);
    sizeHistory();
  }

  // Steps alongside `reference` (the same scenario without avoidance), whose TOM_max bounds
  // the shaping of the avoidance's joint acceleration.
  // The reference evaluates its states' tip-over moments only: its history's TOM, TOM_max and σ
  // are all the shaping reads, and the history is not returned.
  void followReference(Simulator& reference) {
    reference_ = &reference;
    reference.momentsOnly_ = true;
  }

  // False when `control` asked to cancel.
  bool run(SimulationControl* control) {
    start();
    if (reference_ != nullptr) reference_->start();
    for (long k = 0; k <= steps_; ++k) {
      if (reference_ != nullptr) reference_->step(k);
      step(k);
      if (control != nullptr && control->stopAt && k < steps_ && control->stopAt(history_, k)) {
        keepFirstSamples(history_, static_cast<int>(k + 1));
        break;
      }
      if (control == nullptr || (k + 1) % control->progressInterval != 0) continue;
      if (control->cancelRequested.load(std::memory_order_relaxed)) return false;
      if (control->progress) control->progress(k + 1, steps_ + 1);
    }
    if (control != nullptr && control->progress) control->progress(steps_ + 1, steps_ + 1);
    return true;
  }

 private:
  void start() {
    q_ = scenario_.initial.q;
    heading_ = scenario_.initial.heading;
    velocity_ = clampPlatform(scenario_.platform.velocity(0.0));
    if (scenario_.arm.kind == ArmTaskKind::ToolPath) {
      record_.q = q_;
      computeBodyPoses(model_, record_, evaluation_);
      const ToolPath& path = scenario_.arm.toolPath;
      pathOffset_ = path.startAtTool ? Vec3(toolInR() - path.position(0.0)) : Vec3::Zero();
    }
  }

  void sizeHistory() {
    const auto samples = static_cast<std::size_t>(steps_ + 1);
    const auto columns = static_cast<Eigen::Index>(samples);
    const int axes = model_.axisCount();
    history_.time.assign(samples, 0.0);
    history_.q.setZero(n_, columns);
    history_.qd.setZero(n_, columns);
    history_.qdd.setZero(n_, columns);
    history_.platformVelocity.setZero(3, columns);
    history_.platformAcceleration.setZero(3, columns);
    history_.heading.assign(samples, 0.0);
    history_.tom.setZero(axes, columns);
    history_.deltaTom.setZero(axes, columns);
    history_.supportForces.setZero(axes, columns);
    history_.jointTorque.setZero(n_, columns);
    history_.tomMax.assign(samples, 0.0);
    history_.sigma.assign(samples, 0.0);
    history_.sqrtSigma.assign(samples, 0.0);
    history_.status.assign(samples, TipOverStatus::Safe);
    history_.action.assign(samples, AvoidanceAction::Continue);
    history_.toolPosition.setZero(3, columns);
    history_.toolTarget.setConstant(3, columns, std::numeric_limits<double>::quiet_NaN());
  }

  Vec3 toolInR() const { return evaluation_.toolPose.translation - model_.originR(); }

  Vec3 clampPlatform(const Vec3& velocity) const {
    return velocity.cwiseMax(parameters_.platformVelocityMin)
        .cwiseMin(parameters_.platformVelocityMax);
  }

  // The rates the joints may take over the next period: within the rate limits and slow
  // enough to stop on a position limit braking at kLimitBrakingAcceleration (so q + q̇·Δt
  // stays within the limits).
  void rateBounds() {
    for (int i = 0; i < n_; ++i) {
      const ArmJoint& joint = model_.joints()[static_cast<std::size_t>(i)];
      const double below = q_[i] - joint.lowerLimit, above = joint.upperLimit - q_[i];
      lower_[i] =
          -std::min(joint.velocityLimit, stoppingRate(below, kLimitBrakingAcceleration, dt_));
      upper_[i] =
          std::min(joint.velocityLimit, stoppingRate(above, kLimitBrakingAcceleration, dt_));
    }
  }

  // The task's rates for the period at t_k: towards the joint trajectory, or the inverse
  // kinematics of the tool path.
  void nominalRates(double time) {
    switch (scenario_.arm.kind) {
      case ArmTaskKind::Hold:
      case ArmTaskKind::JointTrajectory:
        // Reach the trajectory's next point, shifted by what the avoidance has added so far.
        trajectory_.position(time + dt_, desiredNext_);
        nominal_ = ((desiredNext_ + avoidanceOffset_ - q_) / dt_).cwiseMax(lower_).cwiseMin(upper_);
        break;
      case ArmTaskKind::ToolPath: {
        const ToolPath& path = scenario_.arm.toolPath;
        target_ = path.position(time) + pathOffset_;
        const Vec3 targetNext = path.position(time + dt_) + pathOffset_;
        toolPositionJacobian(model_, parameters_.ikJoints, evaluation_, jacobian_);
        toolVelocity_ = (targetNext - target_) / dt_ +
                        scenario_.arm.inverseKinematics.gain * (target_ - toolPosition_);
        rateSolver_.solve(jacobian_, toolVelocity_, scenario_.arm.inverseKinematics.damping, zero_,
                          lower_, upper_, nominal_);
        break;
      }
    }
  }

  // Algorithm 1 on the task's motion at t_k: its rates for the next period (the suggestion
  // adds to them) and its accelerations, without the transients of earlier suggestions. Sets
  // avoidanceTarget_ (the joint rates it asks to add) and `velocityChange`.
  AvoidanceAction suggest(const Vec3& taskAcceleration, Vec3& velocityChange) {
    avoidanceTarget_.setZero();
    if (parameters_.scheme == AvoidanceScheme::None) return AvoidanceAction::Continue;
    probe_.q = q_;
    probe_.qd = nominal_;
    probe_.qdd = (nominal_ - previousNominal_) / dt_;
    probe_.platform.velocity = velocity_;
    probe_.platform.acceleration = taskAcceleration;
    probe_.heading = heading_;
    avoidance_.held.setZero();
    const Suggestion& suggestion = suggestAvoidance(model_, parameters_, probe_, avoidance_.held,
                                                    avoidance_, SuggestionExtent::ArmStep);
    const AvoidanceAction action = suggestion.action;
    if (action == AvoidanceAction::AdjustArm || action == AvoidanceAction::AdjustArmAndPlatform)
      avoidanceTarget_ = avoidance_.armStep;
    if (action == AvoidanceAction::AdjustPlatform ||
        action == AvoidanceAction::AdjustArmAndPlatform) {
      velocityChange = suggestion.platformVelocityChange;
      // The plan's line search starts next period one rung above this one's (a warm start).
      avoidance_.searchStart = nextSearchStart(suggestion);
    }
    return action;
  }

  // The joint rates for the period with the avoidance adding `added` to the task's, within
  // the limits; a tool path keeps priority (the avoidance acts in its null space).
  void ratesWith(const Eigen::VectorXd& added, Eigen::VectorXd& rates) {
    preferred_ = nominal_ + added;
    if (scenario_.arm.kind == ArmTaskKind::ToolPath) {
      rateSolver_.solve(jacobian_, toolVelocity_, scenario_.arm.inverseKinematics.damping,
                        preferred_, lower_, upper_, rates);
    } else {
      rates = preferred_.cwiseMax(lower_).cwiseMin(upper_);
    }
  }

  // The state at t_k with the joint rates `rates` for the period (and the acceleration that
  // reached them), evaluated: fully, or (a probe) its tip-over moments only.
  const Report& recordWith(const Eigen::VectorXd& rates, bool probe = false) {
    record_.qd = rates;
    record_.qdd = (rates - previousRate_) / dt_;
    return probe ? evaluateTipOverMoments(model_, parameters_, record_, evaluation_)
                 : evaluate(model_, parameters_, record_, evaluation_);
  }

  // The avoidance's rates for the period (avoidanceRate_, rate_) and the state at t_k
  // evaluated with them. With Parameters::avoidanceAccelerationLimit finite, they ramp
  // towards the target at that limit; otherwise their acceleration is shaped (shapeAcceleration).
  const Report& applyAvoidanceRates(long k) {
    if (std::isfinite(parameters_.avoidanceAccelerationLimit)) {
      const double maxChange = parameters_.avoidanceAccelerationLimit * dt_;
      avoidanceRate_ = avoidanceTarget_.array()
                           .max(avoidanceRate_.array() - maxChange)
                           .min(avoidanceRate_.array() + maxChange)
                           .matrix();
    } else if (reference_ != nullptr) {
      const auto s = static_cast<std::size_t>(k);
      const Report* shaped =
          shapeAcceleration(reference_->history_.tomMax[s], reference_->history_.sigma[s]);
      if (shaped != nullptr) return *shaped;
    }
    ratesWith(avoidanceRate_, rate_);
    return recordWith(rate_, momentsOnly_);
  }

  // The acceleration a of the avoidance's rates for the period (docs/theory.md, "The verified
  // plan"): the nearest to reaching avoidanceTarget_ within |a_i| <= kShapingAccelerationLimit
  // such that, to first order in a (TOM is affine in q̈, σ smooth), no TOM of the state at t_k
  // exceeds `tomBound` and σ does not exceed `sigmaBound` (those of the run without avoidance
  // at t_k); then a, a/2, a/4, ... the first whose evaluation keeps TOM_max within the larger
  // of the bound and holding the rates (a = 0), else a = 0 (the trials evaluated as probes, the
  // one accepted completed). Returns the evaluation at the rates chosen (rate_), or null when
  // the last one evaluated is not it.
  const Report* shapeAcceleration(double tomBound, double sigmaBound) {
    const int axes = model_.axisCount();
    ratesWith(avoidanceRate_, rate_);
    wantedAcceleration_ = (avoidanceTarget_ - avoidanceRate_) / dt_;
    if (wantedAcceleration_.isZero(0.0)) return &recordWith(rate_);
    const Report& held = recordWith(rate_, true);
    const double heldMax = held.tomMax;
    for (int i = 0; i < axes; ++i) heldValues_[i] = held.tom[static_cast<std::size_t>(i)];
    heldValues_[axes] = held.sigma;
    for (int j = 0; j < n_; ++j) {
      probeRate_ = avoidanceRate_;
      probeRate_[j] += kShapingProbe * dt_;
      ratesWith(probeRate_, rate_);
      const Report& probe = recordWith(rate_, true);
      for (int i = 0; i < axes; ++i)
        boundRows_(i, j) =
            (probe.tom[static_cast<std::size_t>(i)] - heldValues_[i]) / kShapingProbe;
      boundRows_(axes, j) = (probe.sigma - heldValues_[axes]) / kShapingProbe;
    }
    boundRoom_ = (tomBound - kShapingMargin) - heldValues_.array();
    boundRoom_[axes] = sigmaBound * (1.0 - kShapingSigmaMargin) - heldValues_[axes];
    projection_.project(wantedAcceleration_, kShapingAccelerationLimit, boundRows_, boundRoom_,
                        kShapingSweeps, acceleration_);
    const double tomAllowed = std::max(tomBound, heldMax);
    for (int halving = 0; halving <= kShapingHalvings; ++halving) {
      probeRate_ = avoidanceRate_ + acceleration_ * dt_;
      ratesWith(probeRate_, rate_);
      if (recordWith(rate_, true).tomMax <= tomAllowed) {
        avoidanceRate_ = probeRate_;
        return &completeEvaluation(model_, parameters_, record_, evaluation_);
      }
      acceleration_ /= 2.0;
    }
    return nullptr;
  }

  void step(long k) {
    const double time = static_cast<double>(k) * dt_;
    record_.q = q_;
    computeBodyPoses(model_, record_, evaluation_);
    toolPosition_ = toolInR();

    rateBounds();
    nominalRates(time);
    // Before the first period the arm already moves at the task's rates: no start-up jolt.
    if (k == 0) {
      previousRate_ = nominal_;
      previousNominal_ = nominal_;
    }

    // The platform's task: ξ(t), with what the avoidance changed so far kept (Eq. 36
    // integrates ξ̇).
    const Vec3 taskAcceleration =
        (scenario_.platform.velocity(time + dt_) - scenario_.platform.velocity(time)) / dt_;

    Vec3 velocityChange = Vec3::Zero();
    const AvoidanceAction action = suggest(taskAcceleration, velocityChange);
    const Vec3 nextVelocity = clampPlatform(velocity_ + taskAcceleration * dt_ + velocityChange);

    // The state at t_k as the integrated motion has it, evaluated and recorded.
    record_.platform.velocity = velocity_;
    record_.platform.acceleration = (nextVelocity - velocity_) / dt_;
    record_.heading = heading_;
    const Report& report = applyAvoidanceRates(k);
    store(k, time, report, action);

    // Integrate over [t_k, t_k+1): joint rates held, ξ linear, heading by the trapezoid.
    q_ += rate_ * dt_;
    // Only what the bounds let through counts as the avoidance's: a joint held at a limit
    // neither shifts the trajectory nor builds up a rate it would release at once later.
    avoidanceRate_ = avoidanceRate_.cwiseMax(lower_ - nominal_).cwiseMin(upper_ - nominal_);
    avoidanceOffset_ += avoidanceRate_ * dt_;
    for (int i = 0; i < n_; ++i) {
      const ArmJoint& joint = model_.joints()[static_cast<std::size_t>(i)];
      q_[i] = std::clamp(q_[i], joint.lowerLimit, joint.upperLimit);
    }
    heading_ += 0.5 * (velocity_.z() + nextVelocity.z()) * dt_;
    velocity_ = nextVelocity;
    previousRate_ = rate_;
    previousNominal_ = nominal_;
  }

  void store(long k, double time, const Report& report, AvoidanceAction action) {
    const auto s = static_cast<std::size_t>(k);
    const auto c = static_cast<Eigen::Index>(k);
    const int axes = model_.axisCount();
    history_.time[s] = time;
    history_.q.col(c) = record_.q;
    history_.qd.col(c) = record_.qd;
    history_.qdd.col(c) = record_.qdd;
    history_.platformVelocity.col(c) = record_.platform.velocity;
    history_.platformAcceleration.col(c) = record_.platform.acceleration;
    history_.heading[s] = record_.heading;
    for (int i = 0; i < axes; ++i) {
      const auto a = static_cast<std::size_t>(i);
      history_.tom(i, c) = report.tom[a];
      history_.deltaTom(i, c) = report.deltaTom[a];
      history_.supportForces(i, c) = report.supportForces[a];
    }
    for (int i = 0; i < n_; ++i)
      history_.jointTorque(i, c) = report.jointTorque[static_cast<std::size_t>(i)];
    history_.tomMax[s] = report.tomMax;
    history_.sigma[s] = report.sigma;
    history_.sqrtSigma[s] = std::sqrt(report.sigma);
    history_.status[s] = report.status;
    history_.action[s] = action;
    history_.toolPosition.col(c) = toolPosition_;
    if (scenario_.arm.kind == ArmTaskKind::ToolPath) history_.toolTarget.col(c) = target_;
  }

  const Model& model_;
  const Scenario& scenario_;
  SimulationHistory& history_;
  const Parameters& parameters_;
  const double dt_;
  const long steps_;
  const int n_;
  const JointTrajectory trajectory_;
  Workspace evaluation_;
  AvoidanceWorkspace avoidance_;
  RateSolver rateSolver_;
  PositionJacobian jacobian_;
  State record_;  // the state at t_k, as recorded
  State probe_;   // the state with the task's rates, for the avoidance
  Eigen::VectorXd q_, rate_, previousRate_, nominal_, previousNominal_, preferred_, lower_, upper_;
  Eigen::VectorXd desiredNext_, zero_;
  Eigen::VectorXd avoidanceOffset_;  // Σ avoidanceRate_ · Δt: the joint trajectory's shift
  Eigen::VectorXd avoidanceTarget_;  // the joint rates the avoidance asks for at t_k
  Eigen::VectorXd avoidanceRate_;    // the joint rates it adds, shaped towards the target
  // The run without avoidance, stepped alongside (its TOM_max bounds the shaping); null for it.
  Simulator* reference_ = nullptr;
  bool momentsOnly_ = false;  // this is a reference (followReference)
  HalfspaceProjection projection_;
  Eigen::MatrixXd boundRows_;   // ∂TOM_i/∂a (one row per axis), then ∂σ/∂a
  Eigen::VectorXd heldValues_;  // TOM_i and σ with the avoidance's rates held (a = 0)
  Eigen::VectorXd boundRoom_;   // how far each may rise
  Eigen::VectorXd wantedAcceleration_, acceleration_, probeRate_;
  Vec3 velocity_ = Vec3::Zero();  // ξ at t_k
  double heading_ = 0.0;
  Vec3 pathOffset_ = Vec3::Zero();
  Vec3 target_ = Vec3::Zero();
  Vec3 toolPosition_ = Vec3::Zero();
  Vec3 toolVelocity_ = Vec3::Zero();  // commanded for the period, frame R
};

SimulationSummary summarize(const Scenario& scenario, const SimulationHistory& history) {
  SimulationSummary summary;
  const int samples = history.samples();
  summary.steps = samples - 1;
  summary.duration = summary.steps * scenario.parameters.period;
  summary.maxAbsDeltaTom = history.deltaTom.cwiseAbs().maxCoeff();
  summary.tomMax = *std::max_element(history.tomMax.begin(), history.tomMax.end());
  double sigmaSum = 0.0, sqrtSigmaSum = 0.0;
  for (int k = 0; k < samples; ++k) {
    const auto s = static_cast<std::size_t>(k);
    sigmaSum += history.sigma[s];
    sqrtSigmaSum += history.sqrtSigma[s];
    summary.stable = summary.stable && history.tomMax[s] < 0.0;
    summary.stopRequested = summary.stopRequested || history.status[s] == TipOverStatus::Stop;
  }
  summary.rmsSqrtSigma = std::sqrt(sigmaSum / samples);
  summary.meanSqrtSigma = sqrtSigmaSum / samples;
  const auto last = static_cast<std::size_t>(samples - 1);
  summary.finalMaxAbsDeltaTom = history.deltaTom.col(samples - 1).cwiseAbs().maxCoeff();
  summary.finalTomMax = history.tomMax[last];
  summary.finalSqrtSigma = history.sqrtSigma[last];
  if (scenario.arm.kind == ArmTaskKind::ToolPath) {
    summary.maxToolError = (history.toolPosition - history.toolTarget).colwise().norm().maxCoeff();
  }
  return summary;
}

std::optional<Simulation> simulateWith(const Model& model, const Scenario& scenario,
                                       SimulationControl* control) {
  Simulation simulation;
  validateScenario(model, scenario);
  if (control != nullptr && control->progressInterval <= 0)
    throw std::invalid_argument("progress interval: must be positive");
  Simulator simulator(model, scenario, simulation.history);
  // Without the ramp option, the run without avoidance bounds the avoidance's acceleration.
  Scenario withoutAvoidance;
  SimulationHistory withoutHistory;
  std::optional<Simulator> reference;
  if (scenario.parameters.scheme != AvoidanceScheme::None &&
      !std::isfinite(scenario.parameters.avoidanceAccelerationLimit)) {
    withoutAvoidance = scenario;
    withoutAvoidance.parameters.scheme = AvoidanceScheme::None;
    simulator.followReference(reference.emplace(model, withoutAvoidance, withoutHistory));
  }
  if (!simulator.run(control)) return std::nullopt;
  simulation.summary = summarize(scenario, simulation.history);
  return simulation;
}

}  // namespace

Simulation simulate(const Model& model, const Scenario& scenario) {
  return *simulateWith(model, scenario, nullptr);
}

std::optional<Simulation> simulate(const Model& model, const Scenario& scenario,
                                   SimulationControl& control) {
  return simulateWith(model, scenario, &control);
}

}  // namespace tipover
