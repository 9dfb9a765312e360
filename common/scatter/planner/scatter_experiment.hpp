#pragma once
// The Fig. 5 experiment of seed 002: SMI, Krause's MI greedy and random
// targets, each dropping `sensors` sensors one at a time onto the candidate
// grid, over many seeded trials on common random numbers. Reports the mean
// cumulative realised delta per sensor count, and each method's paired
// difference from MI with its standard error.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scatter/planner/landing_model.hpp"
#include "scatter/planner/lattice_rule.hpp"
#include "scatter/planner/rbf_kernel.hpp"
#include "scatter/planner/smi_planner.hpp"

namespace covernet::core {

enum class ScatterMethod { smi, mi, random };
inline constexpr ScatterMethod kScatterMethods[] = {ScatterMethod::smi, ScatterMethod::mi,
                                                    ScatterMethod::random};
std::string to_string(ScatterMethod method);

// grid x grid candidates {0, s, ..., (grid-1) s}^2, row by row from (0, 0).
std::vector<ScatterPoint> scatter_grid(int grid, double spacing);
// The candidate nearest the candidates' centroid, lowest index on ties: the
// first target of SMI and MI.
std::size_t centre_candidate(const std::vector<ScatterPoint>& candidates);
// Centred on the grid's lower edge, `outside` below it: (2, -2) for 5 x 5, spacing 1.
ScatterPoint default_scatter_start(int grid, double spacing, double outside = 2.0);

struct ScatterConfig {
  int grid = 5;
  double spacing = 1.0;
  std::optional<ScatterPoint> start;  // unset: default_scatter_start(grid, spacing)
  double alpha_x = 0.3;
  double alpha_y = 0.2;
  double beta = 0.01;
  RbfKernel kernel;
  int sensors = 12;
  int trials = 100;
  std::uint64_t seed = 1;
  int quadrature_order =
      kDefaultSmiQuadratureOrder;  // Gauss-Hermite nodes per axis, when lattice_points is 0
  // > 0: SMI's expectation by the shifted Fibonacci lattice of this many
  // points (shift number lattice_shift), the default; 0: Gauss-Hermite.
  int lattice_points = kDefaultSmiLatticePoints;
  std::uint64_t lattice_shift = 0;
  SmiObjective objective = SmiObjective::expected_delta;
  // When SMI conditions each node on its neighbourhood only (smi_local.hpp);
  // the default keeps every set below 1,000 candidates exact.
  SmiLocality smi_locality;
  unsigned threads = 0;  // 0: std::thread::hardware_concurrency()
};

// Returns the first problem with the configuration, or nothing if it is valid.
std::optional<std::string> validate(const ScatterConfig& config);

// The standard-normal rule SMI's expectation uses under config.
std::vector<QuadratureNode> smi_rule(const ScatterConfig& config);

// One method's drops in one trial.
struct ScatterTrial {
  std::vector<std::size_t> targets;    // candidate index aimed at, per drop
  std::vector<ScatterPoint> landings;  // true position, per drop
  std::vector<double> realised_delta;  // per drop (not cumulative)
  // Landings A already determined (ScatterGp::place keeps them out of A, so
  // the trial runs on instead of aborting on an indefinite covariance).
  std::size_t repeated_observations = 0;
};

// Trial `trial` of `method`. Drop k of every method uses the same pair of
// standard-normal draws (from a mt19937_64 seeded from seed and trial), so
// the methods differ only by their targets; random's choices come from a
// second stream. Deterministic for given config, method and trial.
ScatterTrial run_scatter_trial(const ScatterConfig& config, ScatterMethod method, int trial);

struct ScatterRow {
  ScatterMethod method = ScatterMethod::smi;
  int sensors = 0;
  double mean = 0.0;  // mean cumulative realised delta over trials
  double sem = 0.0;
  double paired_diff_vs_mi = 0.0;  // mean over trials of (this - MI), same draws
  double paired_sem_vs_mi = 0.0;
};

struct ScatterResult {
  ScatterConfig config;
  std::vector<ScatterRow> rows;  // method-major (smi, mi, random), then sensors 1..n
  // cumulative[method][trial * sensors + k]: trial's cumulative delta after k + 1 drops.
  std::vector<std::vector<double>> cumulative;
  // Per method (kScatterMethods order): trials with at least one repeated observation.
  std::vector<int> trials_with_repeated_observations;
  const ScatterRow& row(ScatterMethod method, int sensors) const;
};

// Runs every trial of the three methods on config.threads threads; the
// result does not depend on the thread count. progress(done, total) is
// called (serialised) after each trial. Throws std::invalid_argument if
// validate(config) finds a problem.
ScatterResult run_scatter_experiment(const ScatterConfig& config,
                                     const std::function<void(int, int)>& progress = {});

}  // namespace covernet::core
