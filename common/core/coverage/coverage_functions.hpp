#pragma once
// The five purpose-specific coverage evaluation functions H1–H5 of SPEC §5,
// over per-point coverage ratios C_u and quotas α_u (both in [0, 1]). H3 and
// H5 are "lower is better"; the others "higher is better".
//
// "C achieves α" is C ≥ α − kQuotaTolerance: coverage computed from segment
// geometry carries rounding of ~1e-15, and a quota set to exactly the coverage
// a schedule gives must count as achieved.

#include <vector>

namespace covernet::core {

inline constexpr double kQuotaTolerance = 1e-9;

bool quota_achieved(double coverage, double quota);

// Every function throws std::invalid_argument unless the inputs are non-empty,
// of equal size, finite and within [0, 1].
// H1: Σ C_u / n.
double mean_coverage(const std::vector<double>& coverage);
// H2: Σ C'_u / n, C' = C if C ≥ α else 0.
double quota_achieved_coverage(const std::vector<double>& coverage,
                               const std::vector<double>& quota);
// H3: sqrt(Σ (C_u − α_u)² / n).
double quota_deviation(const std::vector<double>& coverage, const std::vector<double>& quota);
// H4: Σ C''_u / n, C'' = (C − α)/(1 − α) if C ≥ α else 0; for α = 1, C'' = 1 if C ≥ 1.
double uncovered_reduction(const std::vector<double>& coverage, const std::vector<double>& quota);
// H5: Σ (α_u − min(C_u, α_u)) / n.
double quota_shortfall(const std::vector<double>& coverage, const std::vector<double>& quota);

struct CoverageScores {
  double h1_mean = 0.0;
  double h2_quota_achieved = 0.0;
  double h3_deviation = 0.0;
  double h4_uncovered_reduction = 0.0;
  double h5_quota_shortfall = 0.0;
};

CoverageScores evaluate_coverage_functions(const std::vector<double>& coverage,
                                           const std::vector<double>& quota);

}  // namespace covernet::core
