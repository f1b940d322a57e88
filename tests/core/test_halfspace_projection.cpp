// The projection behind the simulator's shaped acceleration (core/src/halfspace_projection.hpp),
// against independent truths: the box alone is a clamp, one bound in a box that does not bind
// is the closed-form projection onto a half-space, and on random problems the answer meets
// every bound and no feasible point nearby is nearer to the wanted one (with sweeps enough
// for the dual ascent to converge: with 200, 2 of these 200 problems still pass a bound by
// up to 1.5e-3).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <random>

#include "../../core/src/halfspace_projection.hpp"

namespace tipover {
namespace {

TEST(HalfspaceProjection, TheBoxAloneIsAClamp) {
  HalfspaceProjection projection(3, 1);
  const Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(1, 3);  // a zero row bounds nothing
  const Eigen::VectorXd right = Eigen::VectorXd::Zero(1);
  Eigen::VectorXd wanted(3), x(3);
  wanted << 4.0, -0.5, -7.0;
  projection.project(wanted, 2.0, rows, right, 10, x);
  EXPECT_EQ(x, Eigen::Vector3d(2.0, -0.5, -2.0));
}

TEST(HalfspaceProjection, OneBoundInsideTheBoxIsTheHalfspaceProjection) {
  HalfspaceProjection projection(3, 1);
  Eigen::MatrixXd rows(1, 3);
  rows << 1.0, 2.0, -1.0;
  Eigen::VectorXd right(1), wanted(3), x(3);
  right << 0.5;
  wanted << 1.0, 1.0, 0.0;  // a · w = 3 > 0.5
  projection.project(wanted, 100.0, rows, right, 10, x);
  const Eigen::VectorXd a = rows.row(0).transpose();
  const Eigen::VectorXd expected = wanted - (a.dot(wanted) - right[0]) / a.squaredNorm() * a;
  EXPECT_LT((x - expected).norm(), 1e-12);
}

TEST(HalfspaceProjection, RandomProblemsMeetEveryBoundAndNoFeasiblePointNearbyIsNearer) {
  std::mt19937 rng(917);
  std::normal_distribution<double> normal;
  const int n = 6, m = 5;
  const double limit = 1.0;
  HalfspaceProjection projection(n, m);
  Eigen::MatrixXd rows(m, n);
  Eigen::VectorXd right(m), wanted(n), x(n), y(n);
  for (int trial = 0; trial < 200; ++trial) {
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < n; ++j) rows(i, j) = normal(rng);
    for (int i = 0; i < m; ++i) right[i] = std::abs(normal(rng));  // 0 is feasible
    for (int j = 0; j < n; ++j) wanted[j] = 3.0 * normal(rng);
    projection.project(wanted, limit, rows, right, 5000, x);
    EXPECT_LE(x.cwiseAbs().maxCoeff(), limit);
    EXPECT_LE((rows * x - right).maxCoeff(), 1e-7) << "trial " << trial;
    // The feasible set is convex: every feasible point on a segment from x is no nearer.
    for (int probe = 0; probe < 50; ++probe) {
      for (int j = 0; j < n; ++j) y[j] = normal(rng);
      y = (x + 0.05 * y).cwiseMax(-limit).cwiseMin(limit);
      if ((rows * y - right).maxCoeff() > 0.0) continue;
      EXPECT_GE((y - wanted).norm(), (x - wanted).norm() - 1e-6) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace tipover
