#pragma once
// The five purpose-specific coverage evaluation functions H1–H5 (docs/model.md#camera-coverage),
// over per-point coverage ratios C_u and quotas α_u (both in [0, 1]). H3 and
// H5 are "lower is better"; the others "higher is better".
//
// "C achieves α" is C ≥ α − kQuotaTolerance: coverage computed from segment
// geometry carries rounding of ~1e-15, and a quota set to exactly the coverage
// a schedule gives must count as achieved.

#include <array>
#include <vector>

namespace covernet::core {

inline constexpr double kQuotaTolerance = 1e-9;

bool quota_achieved(double coverage, double quota);

// Every function throws std::invalid_argument unless the inputs are non-empty,
// of equal size, finite and within [0, 1].
// H1: Σ C_u / n.
double mean_coverage(const std::vector<double>& coverage);
// H2: Σ C'_u / n, C' = C if C ≥ α else 0.
double quota_achieved_coverage(const std::vector<double>& coverage, const std::vector<double>& quota);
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

// The scores' names in every output (ropeway coverage.json and summary.json,
// `covernet coverage --json`), the papers' and the dashboard's: H1..H5.
inline constexpr std::array<const char*, 5> kCoverageScoreNames = {"H1", "H2", "H3", "H4", "H5"};
// ropeway coverage.json's names before them, still written beside them for
// one release (deprecated, docs/ropeway.md#outputs).
inline constexpr std::array<const char*, 5> kDeprecatedCoverageScoreNames = {"h1", "h2", "h3", "h4", "h5"};
// H1..H5, in the order of kCoverageScoreNames.
std::array<double, 5> score_values(const CoverageScores& s);

CoverageScores evaluate_coverage_functions(const std::vector<double>& coverage,
                                           const std::vector<double>& quota);

}  // namespace covernet::core
