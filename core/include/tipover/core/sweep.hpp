// Stability maps: a base state swept over one or two parameters, every cell evaluated
// (evaluate.hpp), optionally with its margins (margins.hpp). docs/map-spec.md describes the
// spec file the CLI reads; this is the core of it, in SI units and radians.
//
// Cells are numbered k = i + n_0 · j (i along the first axis, j along the second); a cell's
// numbers depend only on the spec and k, never on the order, the shard or the thread that
// computes it, so a map split in shards and merged equals the map computed at once.
// computeCell takes what evaluate takes and allocates nothing once the workspace is made.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "tipover/core/evaluate.hpp"
#include "tipover/core/margins.hpp"
#include "tipover/core/model.hpp"
#include "tipover/core/parallel.hpp"
#include "tipover/core/parameters.hpp"
#include "tipover/core/position_ik.hpp"
#include "tipover/core/state.hpp"

namespace tipover {

enum class SweepParameter {
  JointPosition,        // q of one joint (rad, m for a prismatic joint)
  ToolX,                // the tool link origin's position in frame R (m), reached by
  ToolY,                // solvePositionIk from the base state's q; the coordinates not swept
  ToolZ,                // stay where the base state has the tool
  PayloadMass,          // kg, at the base state's payload COM
  Slope,                // θ_m, rad
  Heading,              // φ_m, rad
  Speed,                // v_x, m/s
  Acceleration,         // dv_x/dt, m/s²
  LateralAcceleration,  // dv_y/dt, m/s²
  YawRate,              // ω_z, rad/s
};

struct SweepAxis {
  SweepParameter parameter = SweepParameter::PayloadMass;
  int joint = -1;              // JointPosition: which joint
  std::vector<double> values;  // SI, increasing
};

struct SweepSpec {
  std::vector<SweepAxis> axes;  // one or two
  State base;                   // every cell is this state with the axes' values set
  bool margins = false;         // compute every cell's margins too
  MarginOptions marginOptions;
  PositionIkOptions ik;  // a map spec's ik.ikJoints are the robot's Parameters::ikJoints
};

[[nodiscard]] long cellCount(const SweepSpec& spec);

// The value (SI) the axis's parameter has in `state`: what a cell sets, read back.
[[nodiscard]] double sweepValue(const Model& model, const SweepAxis& axis, const State& state,
                                PositionIkWorkspace& ik);
[[nodiscard]] bool hasToolAxis(const SweepSpec& spec);

// The margins a cell keeps, in this order, each before TOM_2, TOM_1 and 0.
inline constexpr int kCellMarginCount = 10;
[[nodiscard]] const MarginSet& cellMargin(const Margins& margins, int index);

// The numbers of a block of cells [first, first + count), one column per cell.
struct SweepResult {
  long first = 0;
  long count = 0;
  std::vector<char> reached;          // 0: a tool target the IK cannot reach (nothing else is set)
  std::vector<double> tomMax, sigma;  // N·m, N²·m²
  std::vector<int> tomMaxAxis;
  std::vector<TipOverStatus> status;
  Eigen::MatrixXd q;                // joints × cells: the cell's joint positions
  Eigen::MatrixXd torque;           // joints × cells: Report::jointTorque of the cell (N·m, N)
  std::vector<double> torqueRatio;  // max over joints of |torque| / effort limit (0: no limits)
  std::vector<int> torqueJoint;     // the joint of that maximum
  // margins: (kCellMarginCount · 3) × cells, row 3 m + t is cellMargin(m)[t]
  Eigen::MatrixXd marginChange;  // Margin::change; NaN when not Bounded
  Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic> marginStatus;  // MarginStatus
};

// A result sized for `count` cells from `first`, for an arm of `joints` joints, with room for
// the margins when `margins`.
[[nodiscard]] SweepResult makeSweepResult(int joints, bool margins, long first, long count);

// One worker's buffers.
struct SweepWorkspace {
  SweepWorkspace(const Model& model, const SweepSpec& spec);
  Workspace evaluation;
  MarginWorkspace margins;
  PositionIkWorkspace ik;
  State state;
  Vec3 baseTool = Vec3::Zero();  // the base state's tool position, frame R
  Eigen::VectorXd seed;          // the IK's start for cell nextCell
  long nextCell = 0;
};

// The cells along the first axis: a line, cells [l · n_0, (l + 1) · n_0).
[[nodiscard]] long lineLength(const SweepSpec& spec);

// The state of cell k: false when its tool target is out of reach (state.q the IK's last try).
// A tool target is solved from the joint positions of the last reached cell before it in its
// line, else (or when that fails) from the base state's: a function of k alone, so shards and
// threads agree. Called for cells in order along a line this costs one IK per cell; a jump
// replays the line up to k.
bool cellState(const Model& model, const SweepSpec& spec, long cell, SweepWorkspace& ws,
               State& state);

// Computes cell k into column k − result.first of `result`; the spec must pass validateSweep.
void computeCell(const Model& model, const Parameters& parameters, const SweepSpec& spec, long cell,
                 SweepWorkspace& ws, SweepResult& result);

// Checks the spec against the model: the base state is valid, one or two axes, and every
// value of every axis keeps the state valid (joint limits, a payload mass >= 0). Throws
// std::invalid_argument naming the axis.
void validateSweep(const Model& model, const SweepSpec& spec);

// Every cell of `result`'s block on `workers` threads (0: one per hardware thread), each with
// its own workspace, after validateSweep. False when `control` cancelled the run.
bool runSweep(const Model& model, const Parameters& parameters, const SweepSpec& spec, int workers,
              SweepResult& result, RunControl* control = nullptr);

// Cells [first, first + count) of shard `index` of `shards`: contiguous, deterministic slices.
struct CellRange {
  long first = 0;
  long count = 0;
};
[[nodiscard]] CellRange shardRange(long cells, int index, int shards);

}  // namespace tipover
