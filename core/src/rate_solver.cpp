#include "tipover/core/rate_solver.hpp"

#include <Eigen/Cholesky>
#include <algorithm>

namespace tipover {

void RateSolver::solve(const PositionJacobian& jacobian, const Vec3& velocity, double damping,
                       const Eigen::VectorXd& preferred, const Eigen::VectorXd& lower,
                       const Eigen::VectorXd& upper, Eigen::VectorXd& rates) {
  const int n = static_cast<int>(preferred.size());
  free_.setOnes();
  rates = preferred.cwiseMax(lower).cwiseMin(upper);
  for (int pass = 0; pass <= n; ++pass) {
    Mat3 normal = damping * damping * Mat3::Identity();
    Vec3 residual = velocity;
    for (int i = 0; i < n; ++i) {
      if (free_[i] != 0.0) {
        normal.noalias() += jacobian.col(i) * jacobian.col(i).transpose();
        residual -= jacobian.col(i) * preferred[i];
      } else {
        residual -= jacobian.col(i) * rates[i];
      }
    }
    const Vec3 multiplier = normal.ldlt().solve(residual);
    bool clamped = false;
    for (int i = 0; i < n; ++i) {
      if (free_[i] == 0.0) continue;
      rates[i] = preferred[i] + jacobian.col(i).dot(multiplier);
      if (rates[i] < lower[i] || rates[i] > upper[i]) {
        rates[i] = std::clamp(rates[i], lower[i], upper[i]);
        free_[i] = 0.0;
        clamped = true;
      }
    }
    if (!clamped) return;
  }
}

}  // namespace tipover
