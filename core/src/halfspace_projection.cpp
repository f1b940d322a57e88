#include "halfspace_projection.hpp"

#include <algorithm>
#include <cmath>

namespace tipover {

HalfspaceProjection::HalfspaceProjection(int variables, int bounds)
    : multipliers_(Eigen::VectorXd::Zero(bounds)),
      centre_(Eigen::VectorXd::Zero(variables)),
      row_(Eigen::VectorXd::Zero(variables)),
      shift_(Eigen::VectorXd::Zero(variables)),
      breakpoints_(Eigen::VectorXd::Zero(2 * variables)) {}

double HalfspaceProjection::multiplier(double right, double limit) {
  const Eigen::VectorXd& row = row_;
  const auto level = [&](double t) {
    return row.dot((centre_ - t * row).cwiseMax(-limit).cwiseMin(limit));
  };
  const double levelAtZero = level(0.0);
  if (levelAtZero <= right) return 0.0;
  // The level falls piecewise linearly in t; its pieces end where a component meets ±limit.
  int count = 0;
  for (Eigen::Index i = 0; i < row.size(); ++i) {
    if (row[i] == 0.0) continue;
    for (const double edge : {limit, -limit}) {
      const double t = (centre_[i] - edge) / row[i];
      if (t > 0.0) breakpoints_[count++] = t;
    }
  }
  std::sort(breakpoints_.data(), breakpoints_.data() + count);
  double before = 0.0;
  double levelBefore = levelAtZero;
  for (int b = 0; b < count; ++b) {
    const double t = breakpoints_[b];
    const double levelAt = level(t);
    if (levelAt <= right) {
      return before + (t - before) * (levelBefore - right) / (levelBefore - levelAt);
    }
    before = t;
    levelBefore = levelAt;
  }
  return count > 0 ? breakpoints_[count - 1] : 0.0;  // as far as the box allows
}

void HalfspaceProjection::project(const Eigen::VectorXd& wanted, double limit,
                                  const Eigen::MatrixXd& rows, const Eigen::VectorXd& right,
                                  int sweeps, Eigen::VectorXd& x) {
  multipliers_.setZero();
  // shift_ is rowsᵀ λ throughout, updated by the change of a multiplier times its row.
  shift_.setZero();
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    bool changed = false;
    for (Eigen::Index j = 0; j < rows.rows(); ++j) {
      row_ = rows.row(j).transpose();
      centre_ = wanted - shift_ + multipliers_[j] * row_;
      const double updated = multiplier(right[j], limit);
      if (updated == multipliers_[j]) continue;
      changed = true;
      shift_ += (updated - multipliers_[j]) * row_;
      multipliers_[j] = updated;
    }
    // A sweep that changes no multiplier is repeated exactly by every later one.
    if (!changed) break;
  }
  x = (wanted - shift_).cwiseMax(-limit).cwiseMin(limit);
}

}  // namespace tipover
