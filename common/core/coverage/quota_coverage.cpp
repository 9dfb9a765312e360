#include "core/coverage/quota_coverage.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace covernet::core {

QuotaCoverage::QuotaCoverage(std::vector<Vec3> points, std::vector<double> quotas)
    : evaluator_(std::move(points)), quotas_(std::move(quotas)) {
  if (quotas_.size() != evaluator_.point_count()) {
    throw std::invalid_argument("coverage: one quota per monitoring point needed");
  }
  for (double q : quotas_) {
    if (!(q >= 0.0 && q <= 1.0)) throw std::invalid_argument("coverage: quotas must lie in [0, 1]");
  }
}

std::vector<double> QuotaCoverage::ratios(double from, double to) const {
  if (!(to > from) || !std::isfinite(from) || !std::isfinite(to)) {
    throw std::invalid_argument("coverage: the window must have a positive, finite length");
  }
  std::vector<double> out;
  out.reserve(size());
  for (std::size_t i = 0; i < size(); ++i) {
    out.push_back(std::clamp(evaluator_.covered(i).measure_within(from, to) / (to - from), 0.0, 1.0));
  }
  return out;
}

CoverageScores QuotaCoverage::scores(const std::vector<double>& ratios) const {
  return evaluate_coverage_functions(ratios, quotas_);
}

CoverageScores QuotaCoverage::scores(double from, double to) const { return scores(ratios(from, to)); }

}  // namespace covernet::core
