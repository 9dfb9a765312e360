#include "core/coverage/coverage_functions.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace covernet::core {

namespace {
void check_unit_values(const std::vector<double>& values, const char* what) {
  if (values.empty()) throw std::invalid_argument("coverage functions: no monitoring points");
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!(values[i] >= 0.0 && values[i] <= 1.0)) {
      throw std::invalid_argument(std::string("coverage functions: ") + what + "[" + std::to_string(i) +
                                  "] must be in [0, 1], got " + std::to_string(values[i]));
    }
  }
}

void check(const std::vector<double>& coverage, const std::vector<double>& quota) {
  check_unit_values(coverage, "coverage");
  check_unit_values(quota, "quota");
  if (coverage.size() != quota.size()) {
    throw std::invalid_argument("coverage functions: " + std::to_string(coverage.size()) +
                                " coverage ratios but " + std::to_string(quota.size()) + " quotas");
  }
}

double mean(double sum, std::size_t n) { return sum / static_cast<double>(n); }
}  // namespace

bool quota_achieved(double coverage, double quota) { return coverage >= quota - kQuotaTolerance; }

double mean_coverage(const std::vector<double>& coverage) {
  check_unit_values(coverage, "coverage");
  double sum = 0.0;
  for (double c : coverage) sum += c;
  return mean(sum, coverage.size());
}

double quota_achieved_coverage(const std::vector<double>& coverage, const std::vector<double>& quota) {
  check(coverage, quota);
  double sum = 0.0;
  for (std::size_t i = 0; i < coverage.size(); ++i) {
    if (quota_achieved(coverage[i], quota[i])) sum += coverage[i];
  }
  return mean(sum, coverage.size());
}

double quota_deviation(const std::vector<double>& coverage, const std::vector<double>& quota) {
  check(coverage, quota);
  double sum = 0.0;
  for (std::size_t i = 0; i < coverage.size(); ++i) {
    const double d = coverage[i] - quota[i];
    sum += d * d;
  }
  return std::sqrt(mean(sum, coverage.size()));
}

double uncovered_reduction(const std::vector<double>& coverage, const std::vector<double>& quota) {
  check(coverage, quota);
  double sum = 0.0;
  for (std::size_t i = 0; i < coverage.size(); ++i) {
    const double c = coverage[i];
    const double a = quota[i];
    if (!quota_achieved(c, a)) continue;
    // With α = 1 the ratio is 0/0; a full quota fully met counts as 1.
    sum += a >= 1.0 ? 1.0 : std::max(0.0, (c - a) / (1.0 - a));
  }
  return mean(sum, coverage.size());
}

double quota_shortfall(const std::vector<double>& coverage, const std::vector<double>& quota) {
  check(coverage, quota);
  double sum = 0.0;
  for (std::size_t i = 0; i < coverage.size(); ++i) {
    sum += quota[i] - std::min(coverage[i], quota[i]);
  }
  return mean(sum, coverage.size());
}

CoverageScores evaluate_coverage_functions(const std::vector<double>& coverage,
                                           const std::vector<double>& quota) {
  return {mean_coverage(coverage), quota_achieved_coverage(coverage, quota), quota_deviation(coverage, quota),
          uncovered_reduction(coverage, quota), quota_shortfall(coverage, quota)};
}

std::array<double, 5> score_values(const CoverageScores& s) {
  return {s.h1_mean, s.h2_quota_achieved, s.h3_deviation, s.h4_uncovered_reduction, s.h5_quota_shortfall};
}

}  // namespace covernet::core
