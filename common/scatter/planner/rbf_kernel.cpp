#include "scatter/planner/rbf_kernel.hpp"

#include <algorithm>
#include <cmath>

namespace covernet::core {

double RbfKernel::operator()(const ScatterPoint& a, const ScatterPoint& b) const {
  const double k = std::exp(-(a - b).squaredNorm() / (2.0 * gamma * gamma));
  return std::max(k, floor);
}

}  // namespace covernet::core
