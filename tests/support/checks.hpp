// Comparisons for the physics tests that print what was expected, what came out and by how
// much they differ.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <vector>

namespace tipover::test {

inline Eigen::VectorXd toEigen(const std::vector<double>& values) {
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

// Every element of `actual` within `tolerance` of `expected`.
template <typename Expected, typename Actual>
::testing::AssertionResult allNear(const Eigen::MatrixBase<Expected>& expected,
                                   const Eigen::MatrixBase<Actual>& actual, double tolerance) {
  if (expected.size() != actual.size()) {
    return ::testing::AssertionFailure()
           << "size " << actual.size() << ", expected " << expected.size();
  }
  const double error = expected.size() == 0 ? 0.0 : (expected - actual).cwiseAbs().maxCoeff();
  if (error <= tolerance) return ::testing::AssertionSuccess();
  const Eigen::IOFormat row(Eigen::FullPrecision, Eigen::DontAlignCols, ", ", ", ", "", "", "[",
                            "]");
  return ::testing::AssertionFailure()
         << "\n  expected " << expected.reshaped().transpose().format(row) << "\n       got "
         << actual.reshaped().transpose().format(row) << "\n  max error " << error
         << " > tolerance " << tolerance;
}

inline ::testing::AssertionResult allNear(const std::vector<double>& expected,
                                          const std::vector<double>& actual, double tolerance) {
  return allNear(toEigen(expected), toEigen(actual), tolerance);
}

}  // namespace tipover::test
