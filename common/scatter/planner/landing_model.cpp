#include "scatter/planner/landing_model.hpp"

#include <algorithm>
#include <cmath>

namespace covernet::core {

Eigen::Matrix2d LandingModel::covariance(const ScatterPoint& target) const {
  const double d = (start - target).norm();
  Eigen::Matrix2d s;
  s << alpha_x * d + beta, beta, beta, alpha_y * d + beta;
  return s;
}

Eigen::Matrix2d LandingModel::covariance_factor(const ScatterPoint& target) const {
  const Eigen::Matrix2d s = covariance(target);
  Eigen::Matrix2d l = Eigen::Matrix2d::Zero();
  l(0, 0) = std::sqrt(std::max(s(0, 0), 0.0));
  l(1, 0) = l(0, 0) > 0.0 ? s(1, 0) / l(0, 0) : 0.0;
  l(1, 1) = std::sqrt(std::max(s(1, 1) - l(1, 0) * l(1, 0), 0.0));
  return l;
}

ScatterPoint LandingModel::landing(const ScatterPoint& target, const Eigen::Vector2d& z) const {
  return target + covariance_factor(target) * z;
}

}  // namespace covernet::core
