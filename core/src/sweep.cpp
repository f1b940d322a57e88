#include "tipover/core/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tipover {
namespace {

bool isToolAxis(SweepParameter parameter) {
  return parameter == SweepParameter::ToolX || parameter == SweepParameter::ToolY ||
         parameter == SweepParameter::ToolZ;
}

// Sets one non-tool parameter of `state`.
void setParameter(const SweepAxis& axis, double value, State& state) {
  switch (axis.parameter) {
    case SweepParameter::JointPosition:
      state.q[axis.joint] = value;
      break;
    case SweepParameter::PayloadMass:
      state.payload.mass = value;
      break;
    case SweepParameter::Slope:
      state.slope = value;
      break;
    case SweepParameter::Heading:
      state.heading = value;
      break;
    case SweepParameter::Speed:
      state.platform.velocity.x() = value;
      break;
    case SweepParameter::Acceleration:
      state.platform.acceleration.x() = value;
      break;
    case SweepParameter::LateralAcceleration:
      state.platform.acceleration.y() = value;
      break;
    case SweepParameter::YawRate:
      state.platform.velocity.z() = value;
      break;
    case SweepParameter::ToolX:
    case SweepParameter::ToolY:
    case SweepParameter::ToolZ:
      break;
  }
}

int toolCoordinate(SweepParameter parameter) {
  return parameter == SweepParameter::ToolX ? 0 : parameter == SweepParameter::ToolY ? 1 : 2;
}

void clearCell(SweepResult& result, Eigen::Index c) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const auto s = static_cast<std::size_t>(c);
  result.reached[s] = 0;
  result.tomMax[s] = result.sigma[s] = result.torqueRatio[s] = nan;
  result.tomMaxAxis[s] = result.torqueJoint[s] = -1;
  result.status[s] = TipOverStatus::Safe;
  result.torque.col(c).setConstant(nan);
  result.marginChange.col(c).setConstant(nan);
  result.marginStatus.col(c).setConstant(static_cast<int>(MarginStatus::Undefined));
}

// The core's joint torques (Report::jointTorque) against the effort limits.
void storeTorques(const Model& model, const Report& report, SweepResult& result, Eigen::Index c) {
  const auto s = static_cast<std::size_t>(c);
  result.torqueRatio[s] = 0.0;
  result.torqueJoint[s] = -1;
  for (int i = 0; i < model.jointCount(); ++i) {
    const ArmJoint& joint = model.joints()[static_cast<std::size_t>(i)];
    const double torque = report.jointTorque[static_cast<std::size_t>(i)];
    result.torque(i, c) = torque;
    if (const double ratio = effortRatio(joint, torque); ratio > result.torqueRatio[s]) {
      result.torqueRatio[s] = ratio;
      result.torqueJoint[s] = i;
    }
  }
}

void storeMargins(const Margins& margins, SweepResult& result, Eigen::Index c) {
  for (int m = 0; m < kCellMarginCount; ++m) {
    const MarginSet& set = cellMargin(margins, m);
    for (int t = 0; t < kMarginThresholdCount; ++t) {
      const Margin& margin = set[static_cast<std::size_t>(t)];
      const int row = kMarginThresholdCount * m + t;
      result.marginStatus(row, c) = static_cast<int>(margin.status);
      result.marginChange(row, c) = margin.status == MarginStatus::Bounded
                                        ? margin.change
                                        : std::numeric_limits<double>::quiet_NaN();
    }
  }
}

}  // namespace

double sweepValue(const Model& model, const SweepAxis& axis, const State& state,
                  PositionIkWorkspace& ik) {
  switch (axis.parameter) {
    case SweepParameter::JointPosition:
      return state.q[axis.joint];
    case SweepParameter::PayloadMass:
      return state.payload.mass;
    case SweepParameter::Slope:
      return state.slope;
    case SweepParameter::Heading:
      return state.heading;
    case SweepParameter::Speed:
      return state.platform.velocity.x();
    case SweepParameter::Acceleration:
      return state.platform.acceleration.x();
    case SweepParameter::LateralAcceleration:
      return state.platform.acceleration.y();
    case SweepParameter::YawRate:
      return state.platform.velocity.z();
    case SweepParameter::ToolX:
    case SweepParameter::ToolY:
    case SweepParameter::ToolZ:
      return toolPositionInR(model, state.q, ik)[toolCoordinate(axis.parameter)];
  }
  return 0.0;
}

long cellCount(const SweepSpec& spec) {
  long cells = 1;
  for (const SweepAxis& axis : spec.axes) cells *= static_cast<long>(axis.values.size());
  return spec.axes.empty() ? 0 : cells;
}

bool hasToolAxis(const SweepSpec& spec) {
  for (const SweepAxis& axis : spec.axes)
    if (isToolAxis(axis.parameter)) return true;
  return false;
}

const MarginSet& cellMargin(const Margins& margins, int index) {
  const MarginSet* sets[kCellMarginCount] = {
      &margins.payloadMass,         &margins.toolForce,
      &margins.accelerationForward, &margins.accelerationBackward,
      &margins.accelerationLeft,    &margins.accelerationRight,
      &margins.yawRateLeft,         &margins.yawRateRight,
      &margins.slopeAtHeading,      &margins.worstSlope};
  return *sets[index];
}

SweepResult makeSweepResult(int joints, bool margins, long first, long count) {
  SweepResult result;
  result.first = first;
  result.count = count;
  const auto cells = static_cast<std::size_t>(count);
  const int n = joints;
  result.reached.assign(cells, 0);
  result.tomMax.assign(cells, 0.0);
  result.sigma.assign(cells, 0.0);
  result.tomMaxAxis.assign(cells, -1);
  result.status.assign(cells, TipOverStatus::Safe);
  result.q.setZero(n, count);
  result.torque.setZero(n, count);
  result.torqueRatio.assign(cells, 0.0);
  result.torqueJoint.assign(cells, -1);
  const int marginRows = margins ? kCellMarginCount * kMarginThresholdCount : 0;
  result.marginChange.setZero(marginRows, count);
  result.marginStatus.setZero(marginRows, count);
  return result;
}

SweepWorkspace::SweepWorkspace(const Model& model, const SweepSpec& spec)
    : evaluation(makeWorkspace(model)),
      margins(makeMarginWorkspace(model, spec.marginOptions)),
      ik(model),
      state(spec.base),
      seed(spec.base.q) {
  if (spec.base.q.size() != model.jointCount())
    throw std::invalid_argument("base state: sized for another model");
  baseTool = toolPositionInR(model, spec.base.q, ik);
}

namespace {

// Sets the non-tool parameters of cell k in `state` (from the base state) and returns the
// tool's target (the base state's tool where no tool axis says otherwise).
Vec3 setCell(const SweepSpec& spec, long cell, const SweepWorkspace& ws, State& state) {
  state = spec.base;
  Vec3 target = ws.baseTool;
  long rest = cell;
  for (const SweepAxis& axis : spec.axes) {
    const long size = static_cast<long>(axis.values.size());
    const double value = axis.values[static_cast<std::size_t>(rest % size)];
    rest /= size;
    if (isToolAxis(axis.parameter)) {
      target[toolCoordinate(axis.parameter)] = value;
    } else {
      setParameter(axis, value, state);
    }
  }
  return target;
}

// The IK of cell k from ws.seed (the line's last reached cell), then, failing that, from the
// base state; the seed moves to the answer when reached, and back to the base state at the
// end of the line.
bool solveToolCell(const Model& model, const SweepSpec& spec, long cell, SweepWorkspace& ws,
                   State& state) {
  const Vec3 target = setCell(spec, cell, ws, state);
  bool reached = solvePositionIk(model, ws.seed, target, spec.ik, ws.ik, state.q);
  if (!reached && ws.seed != spec.base.q)
    reached = solvePositionIk(model, spec.base.q, target, spec.ik, ws.ik, state.q);
  if (reached) ws.seed = state.q;
  ws.nextCell = cell + 1;
  if (ws.nextCell % lineLength(spec) == 0) ws.seed = spec.base.q;
  return reached;
}

}  // namespace

long lineLength(const SweepSpec& spec) {
  return spec.axes.empty() ? 0 : static_cast<long>(spec.axes[0].values.size());
}

bool cellState(const Model& model, const SweepSpec& spec, long cell, SweepWorkspace& ws,
               State& state) {
  if (!hasToolAxis(spec)) {
    (void)setCell(spec, cell, ws, state);
    return true;
  }
  if (cell != ws.nextCell) {  // another line, or a jump: replay this line up to the cell
    ws.seed = spec.base.q;
    for (long c = cell - cell % lineLength(spec); c < cell; ++c)
      (void)solveToolCell(model, spec, c, ws, state);
  }
  return solveToolCell(model, spec, cell, ws, state);
}

void computeCell(const Model& model, const Parameters& parameters, const SweepSpec& spec, long cell,
                 SweepWorkspace& ws, SweepResult& result) {
  const Eigen::Index c = cell - result.first;
  const auto s = static_cast<std::size_t>(c);
  const bool reached = cellState(model, spec, cell, ws, ws.state);
  result.q.col(c) = ws.state.q;
  if (!reached) {
    clearCell(result, c);
    return;
  }
  const Report& report = evaluate(model, parameters, ws.state, ws.evaluation);
  result.reached[s] = 1;
  result.tomMax[s] = report.tomMax;
  result.tomMaxAxis[s] = report.tomMaxAxis;
  result.status[s] = report.status;
  result.sigma[s] = report.sigma;
  storeTorques(model, report, result, c);
  if (spec.margins)
    storeMargins(computeMargins(model, parameters, ws.state, spec.marginOptions, ws.margins),
                 result, c);
}

void validateSweep(const Model& model, const SweepSpec& spec) {
  validateState(model, spec.base);
  if (spec.axes.empty() || spec.axes.size() > 2) throw std::invalid_argument("axes: one or two");
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    const SweepAxis& axis = spec.axes[a];
    const std::string name = "axes[" + std::to_string(a) + "]";
    if (axis.values.empty()) throw std::invalid_argument(name + ": no values");
    if (axis.parameter == SweepParameter::JointPosition &&
        (axis.joint < 0 || axis.joint >= model.jointCount()))
      throw std::invalid_argument(name + ": no such joint");
    // Each parameter enters the state alone, so its two ends bound every cell's value.
    for (const double value : {axis.values.front(), axis.values.back()}) {
      State state = spec.base;
      setParameter(axis, value, state);
      try {
        validateState(model, state);
      } catch (const std::invalid_argument& error) {
        throw std::invalid_argument(name + ": " + error.what());
      }
    }
  }
}

bool runSweep(const Model& model, const Parameters& parameters, const SweepSpec& spec, int workers,
              SweepResult& result, RunControl* control) {
  validateSweep(model, spec);
  const int count = workerCount(workers, result.count);
  std::vector<SweepWorkspace> workspaces;
  workspaces.reserve(static_cast<std::size_t>(count));
  for (int w = 0; w < count; ++w) workspaces.emplace_back(model, spec);
  if (!hasToolAxis(spec)) {
    const auto body = [&](int worker, long item) {
      computeCell(model, parameters, spec, result.first + item,
                  workspaces[static_cast<std::size_t>(worker)], result);
    };
    return parallelFor(result.count, count, body, control);
  }
  // A tool map runs line by line, each line in order, so that every cell is seeded from its
  // neighbour (cellState); the lines the block only partly covers start at the line's first cell.
  const long line = lineLength(spec), end = result.first + result.count;
  const long firstLine = result.first / line, lines = (end - 1) / line - firstLine + 1;
  const auto body = [&](int worker, long item) {
    const long lineStart = (firstLine + item) * line;
    for (long cell = std::max(result.first, lineStart); cell < std::min(end, lineStart + line);
         ++cell)
      computeCell(model, parameters, spec, cell, workspaces[static_cast<std::size_t>(worker)],
                  result);
  };
  return parallelFor(result.count == 0 ? 0 : lines, count, body, control);
}

CellRange shardRange(long cells, int index, int shards) {
  if (shards <= 0 || index < 0 || index >= shards)
    throw std::invalid_argument("shard: needs 0 <= I < N");
  const long first = cells * index / shards;
  const long last = cells * (index + 1) / shards;
  return {first, last - first};
}

}  // namespace tipover
