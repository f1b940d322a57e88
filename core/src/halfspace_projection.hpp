// The point nearest to a wanted one inside a box and below some linear bounds: the
// simulator's shaping of the avoidance's joint acceleration. Internal to tipover_core.
#pragma once

#include <Eigen/Core>

namespace tipover {

// Sized once for `variables` and `bounds` rows; project() allocates nothing.
class HalfspaceProjection {
 public:
  HalfspaceProjection(int variables, int bounds);

  // The x nearest to `wanted` with |x_i| <= limit and rows · x <= right (each row of `rows`
  // one bound), into `x`: x = clamp(wanted − rowsᵀ λ) with the bounds' multipliers λ >= 0
  // found by coordinate ascent on the dual (each multiplier exactly, the others held), for
  // `sweeps` sweeps. The ascent converges, slowly where bounds are nearly parallel: after a
  // few sweeps x may still pass a bound a little (the simulator checks its answer by a full
  // evaluation). Where the bounds cannot all be met in the box, the result goes as far
  // towards them as the box allows.
  void project(const Eigen::VectorXd& wanted, double limit, const Eigen::MatrixXd& rows,
               const Eigen::VectorXd& right, int sweeps, Eigen::VectorXd& x);

 private:
  // The multiplier of the bound in row_ with the others held: the smallest t >= 0 at which
  // row_ · clamp(centre_ − t row_) <= right.
  double multiplier(double right, double limit);

  Eigen::VectorXd multipliers_;
  Eigen::VectorXd centre_;       // wanted − Σ over the other bounds of λ_l rows_lᵀ
  Eigen::VectorXd row_;          // the bound's row
  Eigen::VectorXd shift_;        // rowsᵀ λ
  Eigen::VectorXd breakpoints_;  // where a component of centre − t rowᵀ meets the box
};

}  // namespace tipover
