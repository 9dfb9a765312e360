// The local SMI formulation (smi_local.hpp) against the exact one, at sizes
// where the exact one still runs: per-target expected-gain error for each
// tolerance, next to the lattice's own shift noise (the same exact gains with
// the lattice's second shift), and whether each greedy step picks what the
// exact planner picks on the same state. No timing here (covernet-bench has
// the speed); the table goes into docs/BENCHMARKS.md.
//
//   smi-truncation-study [--grid N]... [--tolerance T]... [--steps S] [--seeds K] [--sample M]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "scatter/planner/lattice_rule.hpp"
#include "scatter/planner/scatter_experiment.hpp"
#include "scatter/planner/scatter_gp.hpp"
#include "scatter/planner/smi_planner.hpp"

namespace {
using namespace covernet::core;

struct Options {
  std::vector<int> grids;
  std::vector<double> tolerances;
  int steps = 20;
  int seeds = 2;
  int sample = 0;  // > 0: every sample-th open target only (exact gains node by node)
};

int usage() {
  std::fprintf(stderr,
               "usage: smi-truncation-study [--grid N]... [--tolerance T]... [--steps S] [--seeds K] "
               "[--sample M]\n");
  return 2;
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return false;
    char* end = nullptr;
    const char* v = argv[++i];
    if (a == "--grid") {
      o.grids.push_back(static_cast<int>(std::strtol(v, &end, 10)));
    } else if (a == "--tolerance") {
      o.tolerances.push_back(std::strtod(v, &end));
    } else if (a == "--steps") {
      o.steps = static_cast<int>(std::strtol(v, &end, 10));
    } else if (a == "--seeds") {
      o.seeds = static_cast<int>(std::strtol(v, &end, 10));
    } else if (a == "--sample") {
      o.sample = static_cast<int>(std::strtol(v, &end, 10));
    } else {
      return false;
    }
    if (end == v || *end != '\0') return false;
  }
  if (o.grids.empty()) o.grids = {20, 30};
  if (o.tolerances.empty()) o.tolerances = {1e-2, 1e-3, 1e-4, 1e-6, 1e-8};
  for (const int g : o.grids)
    if (g < 3) return false;
  for (const double t : o.tolerances)
    if (!(t > 0.0 && t < 1.0)) return false;
  return o.steps >= 1 && o.seeds >= 1 && o.sample >= 0;
}

// Exact gains of `targets`: batched by the planner, or node by node when sampling.
std::vector<double> exact_gains(const ScatterGp& gp, const LandingModel& landing,
                                const std::vector<QuadratureNode>& rule,
                                const std::shared_ptr<const SmiNodes>& nodes,
                                const std::vector<std::size_t>& targets) {
  if (nodes) {
    SmiPlanner p(nodes, SmiObjective::expected_delta);
    return p.expected_gains_of(gp, targets);
  }
  std::vector<double> out;
  for (const std::size_t t : targets)
    out.push_back(reference_expected_gain(gp, landing, rule, t, SmiObjective::expected_delta));
  return out;
}

struct Tally {
  double abs_sum = 0.0, abs_max = 0.0;
  std::size_t n = 0;
  int agree = 0, steps = 0;
  void add(double e) {
    abs_sum += std::abs(e);
    abs_max = std::max(abs_max, std::abs(e));
    ++n;
  }
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) return usage();
  std::printf(
      "grid,candidates,tolerance,radius,states,targets_compared,mean_abs_error,max_abs_error,"
      "shift_noise_mean_abs,shift_noise_max_abs,picks_agree,steps\n");
  for (const int grid : o.grids) {
    const auto v = scatter_grid(grid, 1.0);
    const RbfKernel kernel{1.0, 0.0};
    const LandingModel landing{0.3, 0.2, 0.01, default_scatter_start(grid, 1.0)};
    const auto rule0 = fibonacci_lattice_normal_2d(kDefaultSmiLatticePoints, 0);
    const auto rule1 = fibonacci_lattice_normal_2d(kDefaultSmiLatticePoints, 1);
    const SmiLocality exact{0.0, 1};
    std::shared_ptr<const SmiNodes> exact0, exact1;
    if (o.sample == 0) {
      exact0 = std::make_shared<const SmiNodes>(v, kernel, landing, rule0, exact);
      exact1 = std::make_shared<const SmiNodes>(v, kernel, landing, rule1, exact);
    }
    std::vector<std::shared_ptr<const SmiNodes>> local;
    for (const double t : o.tolerances)
      local.push_back(std::make_shared<const SmiNodes>(v, kernel, landing, rule0, SmiLocality{t, 1}));
    std::vector<Tally> tally(o.tolerances.size());
    Tally noise;
    int states = 0;
    for (int seed = 0; seed < o.seeds; ++seed) {
      std::mt19937_64 rng(static_cast<std::uint64_t>(100 + seed));
      std::normal_distribution<double> n;
      ScatterGp gp(v, kernel);
      // The exact planner's run (lazy) decides the state; every local
      // planner runs alongside on that same state and its pick is compared.
      std::unique_ptr<SmiPlanner> exact_run;
      if (exact0) exact_run = std::make_unique<SmiPlanner>(exact0, SmiObjective::expected_delta);
      std::vector<std::unique_ptr<SmiPlanner>> local_run;
      for (const auto& l : local)
        local_run.push_back(std::make_unique<SmiPlanner>(l, SmiObjective::expected_delta));
      for (int k = 0; k < o.steps; ++k) {
        std::size_t target = centre_candidate(v);
        if (k > 0) {
          std::vector<std::size_t> sample;
          const auto& open = gp.unselected();
          const std::size_t every = o.sample > 0 ? static_cast<std::size_t>(o.sample) : 1;
          for (std::size_t i = static_cast<std::size_t>(seed + k) % every; i < open.size(); i += every)
            sample.push_back(open[i]);
          // Errors on a few states per run: the first, a middle and the last step.
          const bool measure = k == 1 || k == o.steps / 2 || k == o.steps - 1;
          std::vector<double> g0;
          if (measure) {
            ++states;
            g0 = exact_gains(gp, landing, rule0, exact0, sample);
            const auto g1 = exact_gains(gp, landing, rule1, exact1, sample);
            for (std::size_t i = 0; i < sample.size(); ++i) noise.add(g1[i] - g0[i]);
          }
          std::size_t exact_pick = 0;
          if (exact_run) exact_pick = exact_run->next(gp);
          for (std::size_t t = 0; t < local.size(); ++t) {
            if (measure) {
              SmiPlanner p(local[t], SmiObjective::expected_delta);
              const auto gl = p.expected_gains_of(gp, sample);
              for (std::size_t i = 0; i < sample.size(); ++i) tally[t].add(gl[i] - g0[i]);
            }
            const std::size_t pick = local_run[t]->next(gp);
            if (exact_run) {
              tally[t].agree += pick == exact_pick ? 1 : 0;
              ++tally[t].steps;
            }
          }
          target = exact_run ? exact_pick : local_run.back()->next(gp);
        }
        gp.place(landing.landing(v[target], Eigen::Vector2d(n(rng), n(rng))));
      }
    }
    for (std::size_t t = 0; t < o.tolerances.size(); ++t) {
      std::printf("%d,%zu,%g,%.3f,%d,%zu,%.3g,%.3g,%.3g,%.3g,%d,%d\n", grid, v.size(), o.tolerances[t],
                  smi_neighbourhood_radius(kernel, o.tolerances[t]), states, tally[t].n,
                  tally[t].abs_sum / static_cast<double>(tally[t].n), tally[t].abs_max,
                  noise.abs_sum / static_cast<double>(noise.n), noise.abs_max, tally[t].agree,
                  tally[t].steps);
      std::fflush(stdout);
    }
  }
  return 0;
}
