#include "core/coverage/coverage_functions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

using covernet::core::evaluate_coverage_functions;
using covernet::core::mean_coverage;
using covernet::core::quota_achieved;
using covernet::core::quota_achieved_coverage;
using covernet::core::quota_deviation;
using covernet::core::quota_shortfall;
using covernet::core::uncovered_reduction;

namespace {
// Paper Table 1: coverage of points 1..6 in the Fig. 1 schedule.
const std::vector<double> kFig1Coverage = {0.32, 0.52, 0.64, 0.64, 0.52, 0.32};
const std::vector<double> kUniformQuota(6, 0.5);
const std::vector<double> kGradedQuota = {0.3, 0.5, 0.6, 0.6, 0.5, 0.3};
}  // namespace

// Exact values from the closed forms, then the paper's printed numbers within
// the rounding of their printed digits.
TEST(CoverageFunctions, PaperFig1MeanCoverage) {
  const double h1 = mean_coverage(kFig1Coverage);
  EXPECT_NEAR(h1, (0.32 + 0.52 + 0.64) / 3.0, 1e-9);
  EXPECT_NEAR(h1, 0.49, 0.005);
}

TEST(CoverageFunctions, PaperFig1UniformQuota) {
  const double h2 = quota_achieved_coverage(kFig1Coverage, kUniformQuota);
  EXPECT_NEAR(h2, (0.52 + 0.64) / 3.0, 1e-9);  // points 1 and 6 miss 0.5
  EXPECT_NEAR(h2, 0.39, 0.005);
  const double h3 = quota_deviation(kFig1Coverage, kUniformQuota);
  EXPECT_NEAR(h3, std::sqrt((0.18 * 0.18 + 0.02 * 0.02 + 0.14 * 0.14) / 3.0), 1e-9);
  EXPECT_NEAR(h3, 0.13, 0.005);
  // Not printed in the paper; closed forms.
  EXPECT_NEAR(uncovered_reduction(kFig1Coverage, kUniformQuota), (0.04 + 0.28) / 3.0, 1e-9);
  EXPECT_NEAR(quota_shortfall(kFig1Coverage, kUniformQuota), 0.18 / 3.0, 1e-9);
}

TEST(CoverageFunctions, PaperFig1GradedQuota) {
  const double h3 = quota_deviation(kFig1Coverage, kGradedQuota);
  const double h4 = uncovered_reduction(kFig1Coverage, kGradedQuota);
  const double h5 = quota_shortfall(kFig1Coverage, kGradedQuota);

  // Exact: every point exceeds its quota by 0.02, 0.02, 0.04 (points 1/6, 2/5, 3/4).
  EXPECT_NEAR(h3, std::sqrt(0.0008), 1e-9);                             // 0.028284...
  EXPECT_NEAR(h4, (0.02 / 0.7 + 0.02 / 0.5 + 0.04 / 0.4) / 3.0, 1e-9);  // 0.056190...
  EXPECT_NEAR(h5, 0.0, 1e-12);
  EXPECT_NEAR(quota_achieved_coverage(kFig1Coverage, kGradedQuota), mean_coverage(kFig1Coverage), 1e-12);

  // The paper prints H3 = 0.029 and H4 = 0.057, which the exact values do not
  // round to (0.02828 -> 0.028, 0.05619 -> 0.056); apparently they come from
  // rounded intermediates (C'' of point 1, 0.0286, rounded to 0.03 gives
  // H4 = 0.0567). So these two hold only within one unit of the last printed
  // digit, not within half a unit like the paper's other numbers.
  EXPECT_NEAR(h3, 0.029, 0.001);
  EXPECT_NEAR(h4, 0.057, 0.001);
  EXPECT_GT(std::abs(h3 - 0.029), 0.0005);  // documents that half-unit rounding fails
  EXPECT_GT(std::abs(h4 - 0.057), 0.0005);
  EXPECT_NEAR(h4, (0.03 + 0.04 + 0.1) / 3.0, 0.0005);  // the rounded-intermediate reading
  EXPECT_NEAR(h5, 0.0, 0.0005);
}

TEST(CoverageFunctions, EvaluateAllMatchesTheSingleFunctions) {
  const auto s = evaluate_coverage_functions(kFig1Coverage, kGradedQuota);
  EXPECT_EQ(s.h1_mean, mean_coverage(kFig1Coverage));
  EXPECT_EQ(s.h2_quota_achieved, quota_achieved_coverage(kFig1Coverage, kGradedQuota));
  EXPECT_EQ(s.h3_deviation, quota_deviation(kFig1Coverage, kGradedQuota));
  EXPECT_EQ(s.h4_uncovered_reduction, uncovered_reduction(kFig1Coverage, kGradedQuota));
  EXPECT_EQ(s.h5_quota_shortfall, quota_shortfall(kFig1Coverage, kGradedQuota));
}

TEST(CoverageFunctions, FullQuotaCountsOnlyWhenFullyCovered) {
  EXPECT_DOUBLE_EQ(uncovered_reduction({1.0, 0.99}, {1.0, 1.0}), 0.5);
  EXPECT_DOUBLE_EQ(quota_achieved_coverage({1.0, 0.99}, {1.0, 1.0}), 0.5);
  EXPECT_NEAR(quota_shortfall({1.0, 0.99}, {1.0, 1.0}), 0.005, 1e-12);
}

TEST(CoverageFunctions, ZeroQuotaIsAlwaysAchieved) {
  EXPECT_DOUBLE_EQ(quota_achieved_coverage({0.0, 0.4}, {0.0, 0.0}), 0.2);
  EXPECT_DOUBLE_EQ(uncovered_reduction({0.0, 0.4}, {0.0, 0.0}), 0.2);
}

// Coverage computed from geometry carries rounding; a quota equal to the true
// coverage must count as achieved either way the rounding falls.
TEST(CoverageFunctions, QuotaEqualToCoverageWithinRoundingIsAchieved) {
  const double c = 0.1 + 0.2;  // 0.30000000000000004
  EXPECT_TRUE(quota_achieved(0.3, c));
  EXPECT_TRUE(quota_achieved(c, 0.3));
  EXPECT_FALSE(quota_achieved(0.3 - 1e-6, 0.3));
  EXPECT_DOUBLE_EQ(quota_achieved_coverage({0.3}, {c}), 0.3);
  EXPECT_GE(uncovered_reduction({0.3}, {c}), 0.0);
}

TEST(CoverageFunctions, RejectsInvalidInput) {
  EXPECT_THROW(mean_coverage({}), std::invalid_argument);
  EXPECT_THROW(mean_coverage({1.2}), std::invalid_argument);
  EXPECT_THROW(quota_deviation({0.5}, {0.5, 0.5}), std::invalid_argument);
  EXPECT_THROW(quota_achieved_coverage({0.5}, {-0.1}), std::invalid_argument);
  EXPECT_THROW(uncovered_reduction({0.5}, {1.5}), std::invalid_argument);
  EXPECT_THROW(quota_shortfall({NAN}, {0.5}), std::invalid_argument);
  EXPECT_THROW(evaluate_coverage_functions({0.5, 0.5}, {0.5}), std::invalid_argument);
}
