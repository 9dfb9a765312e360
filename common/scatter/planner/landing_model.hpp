#pragma once
// Where a dropped sensor lands: N(target, Sigma) with the paper's
// Sigma = [[a_x d + b, b], [b, a_y d + b]], d = |start - target|, so the
// scatter grows with the distance flown from the start position.

#include <Eigen/Core>

#include "scatter/planner/rbf_kernel.hpp"

namespace covernet::core {

struct LandingModel {
  double alpha_x = 0.3;
  double alpha_y = 0.2;
  double beta = 0.01;
  ScatterPoint start{2.0, -2.0};

  Eigen::Matrix2d covariance(const ScatterPoint& target) const;
  // Lower factor L with L L^T = covariance(target). Sigma is only positive
  // semi-definite when alpha = 0 (every entry beta), so the second pivot is
  // clamped at zero rather than failing.
  Eigen::Matrix2d covariance_factor(const ScatterPoint& target) const;
  // target + L z for a pair z of standard-normal draws.
  ScatterPoint landing(const ScatterPoint& target, const Eigen::Vector2d& z) const;
};

}  // namespace covernet::core
