#include "commands/plan_scatter_command.hpp"

#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "exit_codes.hpp"
#include "scatter/planner/scatter_experiment.hpp"
#include "scatter/planner/scatter_output.hpp"

namespace covernet::cli {

namespace {
struct PlanScatterOptions {
  std::vector<double> alpha{0.3, 0.2};
  int sensors = 12;
  int trials = 100;
  std::uint64_t seed = 1;
  int grid = 5;
  int quadrature = core::kDefaultSmiQuadratureOrder;
  int lattice = core::kDefaultSmiLatticePoints;
  bool quadrature_given = false;  // --quadrature without --lattice: Gauss-Hermite
  std::uint64_t lattice_shift = 0;
  std::string objective = "delta";
  double smi_tolerance = core::kDefaultSmiTolerance;
  long long smi_local_from = static_cast<long long>(core::kDefaultSmiLocalFrom);
  unsigned threads = 0;
  std::string out;
};

// Bounds on the work one command takes on, so that a typo cannot take hours
// or all memory: the GP's work grows with the cube of the grid's candidates
// and its memory with their square (--grid 100 ran out of memory), every
// trial's result is kept (--trials 1e9 allocated it all up front), and the
// lattice's points are evaluated for every candidate.
constexpr int kMaxGrid = 20;
constexpr int kMaxTrials = 100000;
constexpr int kMaxLattice = 1000000;

std::string work_problem(const PlanScatterOptions& o) {
  if (o.grid > kMaxGrid) {
    return "--grid " + std::to_string(o.grid) + " exceeds " + std::to_string(kMaxGrid) + " (" +
           std::to_string(kMaxGrid * kMaxGrid) + " candidates; the work grows with their cube)";
  }
  if (o.trials > kMaxTrials) {
    return "--trials " + std::to_string(o.trials) + " exceeds " + std::to_string(kMaxTrials) +
           " (every trial's result is kept in memory)";
  }
  if (o.lattice > kMaxLattice) {
    return "--lattice " + std::to_string(o.lattice) + " exceeds " + std::to_string(kMaxLattice) + " points";
  }
  return {};
}

int run_plan_scatter(const PlanScatterOptions& o) {
  if (o.alpha.size() != 2) {
    std::cerr << "covernet plan-scatter: --alpha needs two numbers AX,AY, got " << o.alpha.size() << "\n";
    return kExitBadInput;
  }
  if (const std::string why = work_problem(o); !why.empty()) {
    std::cerr << "covernet plan-scatter: " << why << "\n";
    return kExitBadInput;
  }
  core::ScatterConfig config;
  config.alpha_x = o.alpha[0];
  config.alpha_y = o.alpha[1];
  config.sensors = o.sensors;
  config.trials = o.trials;
  config.seed = o.seed;
  config.grid = o.grid;
  config.quadrature_order = o.quadrature;
  config.lattice_points = o.quadrature_given ? 0 : o.lattice;
  config.lattice_shift = o.lattice_shift;
  config.threads = o.threads;
  if (o.smi_local_from < 1) {
    std::cerr << "covernet plan-scatter: --smi-local-from must be at least 1 candidate, got "
              << o.smi_local_from << "\n";
    return kExitBadInput;
  }
  config.smi_locality = {o.smi_tolerance, static_cast<std::size_t>(o.smi_local_from)};
  config.objective =
      o.objective == "ratio" ? core::SmiObjective::expected_ratio : core::SmiObjective::expected_delta;
  if (const auto problem = core::validate(config)) {
    std::cerr << "covernet plan-scatter: " << *problem << "\n";
    return kExitBadInput;
  }

  const auto started = std::chrono::steady_clock::now();
  const int step = std::max(1, config.trials / 10);
  core::ScatterResult result;
  try {
    result = core::run_scatter_experiment(config, [&](int done, int total) {
      // A line per tenth keeps long runs visibly alive without flooding logs.
      if (done % step == 0 || done == total) {
        std::printf("trials %d/%d\n", done, total);
        std::fflush(stdout);
      }
    });
  } catch (const std::domain_error&) {
    // The candidates' covariance: what the user chose, not an internal fault.
    std::cerr << "covernet plan-scatter: --grid " << o.grid << " with --alpha " << o.alpha[0] << ","
              << o.alpha[1]
              << ": the landing model's covariance is numerically singular (candidates too many or too "
                 "close for the kernel, or the scatter too large); choose a smaller --grid or --alpha\n";
    return kExitBadInput;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  std::printf("\n(alpha_x, alpha_y) = (%g, %g), %d trials, seed %llu, %.2f s\n", config.alpha_x,
              config.alpha_y, config.trials, static_cast<unsigned long long>(config.seed), wall);
  std::printf("%-7s %7s %11s %9s %12s %10s\n", "method", "sensors", "mean_cum_d", "sem", "diff_vs_mi",
              "paired_sem");
  for (const auto& r : result.rows) {
    std::printf("%-7s %7d %11.4f %9.4f %+12.4f %10.4f\n", core::to_string(r.method).c_str(), r.sensors,
                r.mean, r.sem, r.paired_diff_vs_mi, r.paired_sem_vs_mi);
  }
  // A landing the placed sensors already determine is a repeated observation:
  // kept out of A so the trial finishes; counted so that nothing is hidden.
  std::printf("trials with a repeated observation (landing kept out of A):");
  for (std::size_t m = 0; m < std::size(core::kScatterMethods); ++m) {
    std::printf(" %s %d", core::to_string(core::kScatterMethods[m]).c_str(),
                result.trials_with_repeated_observations[m]);
  }
  std::printf(" of %d\n", config.trials);
  std::vector<std::filesystem::path> written;
  try {
    written = core::write_scatter_outputs(o.out, result);
  } catch (const std::filesystem::filesystem_error& e) {  // the folder itself (a file, under /proc)
    std::cerr << "covernet plan-scatter: --out " << o.out << ": cannot create it: " << e.code().message()
              << "\n";
    return kExitBadInput;
  }
  for (const auto& path : written) std::cout << "wrote    " << path.string() << "\n";
  return kExitOk;
}
}  // namespace

void register_plan_scatter_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<PlanScatterOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plan-scatter", "Seed 002, Fig. 5: SMI vs MI greedy vs random sensor scattering by drone");
  cmd->add_option("--alpha", options->alpha, "Scatter growth per metre flown, AX,AY (>= 0)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--sensors", options->sensors, "Sensors dropped per trial (<= candidates)")
      ->capture_default_str();
  cmd->add_option("--trials", options->trials, "Trials per method (>= 1)")->capture_default_str();
  cmd->add_option("--seed", options->seed, "Seed of the landing draws")->capture_default_str();
  cmd->add_option("--grid", options->grid, "Candidate grid edge (grid x grid, 1 m apart)")
      ->capture_default_str();
  auto* quadrature = cmd->add_option("--quadrature", options->quadrature,
                                     "Gauss-Hermite nodes per axis for SMI's expectation (without --lattice: "
                                     "Gauss-Hermite instead of the default lattice)")
                         ->capture_default_str();
  auto* lattice =
      cmd->add_option("--lattice", options->lattice,
                      "SMI's expectation by a shifted Fibonacci lattice of N points (the default; "
                      "e.g. 1597); 0: Gauss-Hermite")
          ->capture_default_str();
  cmd->add_option("--lattice-shift", options->lattice_shift, "Shift number of the lattice (0, 1, ...)")
      ->capture_default_str();
  cmd->add_option("--objective", options->objective,
                  "SMI objective: delta = E[1/2 log ratio], ratio = eq. (6) literally, E[ratio]")
      ->check(CLI::IsMember({"delta", "ratio"}))
      ->capture_default_str();
  cmd->add_option("--smi-tolerance", options->smi_tolerance,
                  "SMI at field scale: condition each landing node only on the candidates and sensors whose "
                  "kernel value is at least this (in [0, 1); 0: every candidate, exact)")
      ->capture_default_str();
  cmd->add_option("--smi-local-from", options->smi_local_from,
                  "Candidate count from which --smi-tolerance applies (below it SMI is exact)")
      ->capture_default_str();
  cmd->add_option("--threads", options->threads, "Worker threads (0: one per core)")->capture_default_str();
  cmd->add_option("--out", options->out, "Folder to write scatter.csv, trials.csv and scatter.svg to")
      ->required();
  cmd->callback([options, &exit_code, quadrature, lattice] {
    options->quadrature_given = quadrature->count() > 0 && lattice->count() == 0;
    try {
      exit_code = run_plan_scatter(*options);
    } catch (const std::exception& e) {
      std::cerr << "covernet plan-scatter: " << e.what() << "\n";
      exit_code = kExitFailure;
    }
  });
}

}  // namespace covernet::cli
