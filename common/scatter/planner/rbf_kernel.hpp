#pragma once
// The GP covariance of seed 002: a radial basis function kernel with unit
// prior variance, floored so that far-apart sensors keep a small covariance.

#include <Eigen/Core>

namespace covernet::core {

using ScatterPoint = Eigen::Vector2d;

// K(a, b) = max(exp(-|a - b|^2 / (2 gamma^2)), floor). The paper says "if
// K < epsilon then K = epsilon" (a floor, not Krause's sparsification to 0),
// so a value below the floor is raised to it; K(a, a) = 1 is the prior variance.
struct RbfKernel {
  double gamma = 1.0;
  double floor = 0.01;

  double operator()(const ScatterPoint& a, const ScatterPoint& b) const;
};

}  // namespace covernet::core
