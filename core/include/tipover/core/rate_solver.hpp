// Damped least squares on the tool's position with box bounds, shared by the simulator's
// resolved-rate IK (simulate.cpp) and the position IK of a map's tool axes (sweep.cpp).
#pragma once

#include <Eigen/Core>

#include "tipover/core/model.hpp"

namespace tipover {

using PositionJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic>;

// Minimizes |J u − v|² + λ² |u − preferred|² over the joints not held at a bound; a joint whose
// solution passes its bound is held there and the others are solved again. Sized once for the
// arm; solve() allocates nothing.
class RateSolver {
 public:
  explicit RateSolver(int joints) : free_(joints) {}

  void solve(const PositionJacobian& jacobian, const Vec3& velocity, double damping,
             const Eigen::VectorXd& preferred, const Eigen::VectorXd& lower,
             const Eigen::VectorXd& upper, Eigen::VectorXd& rates);

 private:
  Eigen::VectorXd free_;  // 1 for a joint still solved for, 0 for one held at a bound
};

}  // namespace tipover
