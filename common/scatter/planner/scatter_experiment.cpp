#include "scatter/planner/scatter_experiment.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>
#include <random>
#include <stdexcept>
#include <thread>

#include "scatter/planner/lattice_rule.hpp"
#include "scatter/planner/mi_greedy.hpp"
#include "scatter/planner/scatter_gp.hpp"
#include "scatter/planner/scatter_random.hpp"

namespace covernet::core {

namespace {

LandingModel landing_of(const ScatterConfig& c) {
  return {c.alpha_x, c.alpha_y, c.beta, c.start.value_or(default_scatter_start(c.grid, c.spacing))};
}

}  // namespace

std::size_t centre_candidate(const std::vector<ScatterPoint>& v) {
  ScatterPoint centroid = ScatterPoint::Zero();
  for (const auto& p : v) centroid += p;
  centroid /= static_cast<double>(v.size());
  std::size_t best = 0;
  for (std::size_t i = 1; i < v.size(); ++i) {
    if ((v[i] - centroid).squaredNorm() < (v[best] - centroid).squaredNorm()) best = i;
  }
  return best;
}

namespace {

ScatterTrial run_trial(const ScatterConfig& config, ScatterMethod method, int trial,
                       const std::vector<ScatterPoint>& candidates,
                       const std::shared_ptr<const SmiNodes>& nodes) {
  const LandingModel landing = landing_of(config);
  const std::uint64_t trial_seed = scatter_trial_seed(config.seed, trial);
  std::mt19937_64 draws(trial_seed);
  std::mt19937_64 choices(scatter_choice_seed(trial_seed));

  ScatterGp gp(candidates, config.kernel);
  LazyGreedyMi mi;
  std::unique_ptr<SmiPlanner> smi;
  if (method == ScatterMethod::smi) smi = std::make_unique<SmiPlanner>(nodes, config.objective);

  ScatterTrial out;
  for (int k = 0; k < config.sensors; ++k) {
    // Drawn before choosing, so every method consumes the stream identically.
    const Eigen::Vector2d z = standard_normal_pair(draws);
    std::size_t target = 0;
    if (method == ScatterMethod::random) {
      target = gp.unselected()[uniform_index(choices, gp.unselected().size())];
    } else if (k == 0) {
      target = centre_candidate(candidates);
    } else {
      target = method == ScatterMethod::smi ? smi->next(gp) : mi.next(gp);
    }
    const ScatterPoint p = landing.landing(candidates[target], z);
    out.targets.push_back(target);
    out.landings.push_back(p);
    out.realised_delta.push_back(gp.realised_delta(p));
    gp.place(p);
  }
  out.repeated_observations = gp.repeated_observations();
  return out;
}

}  // namespace

std::string to_string(ScatterMethod method) {
  switch (method) {
    case ScatterMethod::smi:
      return "smi";
    case ScatterMethod::mi:
      return "mi";
    case ScatterMethod::random:
      return "random";
  }
  return "?";
}

std::vector<ScatterPoint> scatter_grid(int grid, double spacing) {
  std::vector<ScatterPoint> v;
  for (int r = 0; r < grid; ++r) {
    for (int c = 0; c < grid; ++c) v.emplace_back(c * spacing, r * spacing);
  }
  return v;
}

ScatterPoint default_scatter_start(int grid, double spacing, double outside) {
  return {0.5 * (grid - 1) * spacing, -outside};
}

std::optional<std::string> validate(const ScatterConfig& c) {
  if (c.grid < 1) return "grid must be at least 1";
  if (!(c.spacing > 0.0)) return "spacing must be positive";
  if (!(c.alpha_x >= 0.0) || !(c.alpha_y >= 0.0) || !std::isfinite(c.alpha_x) || !std::isfinite(c.alpha_y)) {
    return "alpha must be two finite numbers >= 0";
  }
  if (!(c.beta >= 0.0) || !std::isfinite(c.beta)) return "beta must be finite and >= 0";
  if (c.sensors < 1) return "sensors must be at least 1";
  if (c.sensors > c.grid * c.grid) {
    return "sensors (" + std::to_string(c.sensors) + ") exceeds the " + std::to_string(c.grid * c.grid) +
           " candidates";
  }
  if (c.trials < 1) return "trials must be at least 1";
  if (c.quadrature_order < 1 || c.quadrature_order > 64) return "quadrature order must be in 1..64";
  if (c.lattice_points != 0) {
    if (const auto problem = lattice_size_problem(c.lattice_points)) return *problem;
  }
  if (!(c.kernel.gamma > 0.0) || !(c.kernel.floor >= 0.0)) return "kernel gamma must be > 0, floor >= 0";
  if (const auto problem = smi_locality_problem(c.smi_locality)) return *problem;
  return std::nullopt;
}

std::vector<QuadratureNode> smi_rule(const ScatterConfig& c) {
  return smi_expectation_rule(c.lattice_points, c.lattice_shift, c.quadrature_order);
}

ScatterTrial run_scatter_trial(const ScatterConfig& config, ScatterMethod method, int trial) {
  if (const auto problem = validate(config)) throw std::invalid_argument(*problem);
  const auto candidates = scatter_grid(config.grid, config.spacing);
  const auto nodes = std::make_shared<const SmiNodes>(candidates, config.kernel, landing_of(config),
                                                      smi_rule(config), config.smi_locality);
  return run_trial(config, method, trial, candidates, nodes);
}

const ScatterRow& ScatterResult::row(ScatterMethod method, int sensors) const {
  for (const auto& r : rows) {
    if (r.method == method && r.sensors == sensors) return r;
  }
  throw std::out_of_range("ScatterResult: no such row");
}

ScatterResult run_scatter_experiment(const ScatterConfig& config,
                                     const std::function<void(int, int)>& progress) {
  if (const auto problem = validate(config)) throw std::invalid_argument(*problem);
  const auto candidates = scatter_grid(config.grid, config.spacing);
  const auto nodes = std::make_shared<const SmiNodes>(candidates, config.kernel, landing_of(config),
                                                      smi_rule(config), config.smi_locality);
  const auto s = static_cast<std::size_t>(config.sensors);
  const auto trials = static_cast<std::size_t>(config.trials);
  constexpr std::size_t kMethods = std::size(kScatterMethods);
  // cumulative[m][trial * s + k]: filled by trial index, so threads only
  // decide who computes a trial, never what it yields or where it goes.
  std::vector<std::vector<double>> cumulative(kMethods, std::vector<double>(trials * s, 0.0));
  std::vector<std::vector<char>> repeated(kMethods, std::vector<char>(trials, 0));

  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  int done = 0;
  std::exception_ptr failure;
  auto worker = [&] {
    for (std::size_t t = next++; t < trials; t = next++) {
      try {
        for (std::size_t m = 0; m < kMethods; ++m) {
          const auto trial = run_trial(config, kScatterMethods[m], static_cast<int>(t), candidates, nodes);
          double sum = 0.0;
          for (std::size_t k = 0; k < s; ++k) cumulative[m][t * s + k] = sum += trial.realised_delta[k];
          repeated[m][t] = trial.repeated_observations > 0 ? 1 : 0;
        }
      } catch (...) {
        const std::lock_guard lock(progress_mutex);
        if (!failure) failure = std::current_exception();
        next = trials;
        return;
      }
      const std::lock_guard lock(progress_mutex);
      ++done;
      if (progress) progress(done, config.trials);
    }
  };
  unsigned threads = config.threads != 0 ? config.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, trials));
  std::vector<std::thread> pool;
  for (unsigned i = 1; i < threads; ++i) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);

  ScatterResult result;
  result.config = config;
  const std::size_t mi_index = 1;
  const double n = static_cast<double>(trials);
  auto mean_sem = [&](auto&& value) {
    double sum = 0.0;
    for (std::size_t t = 0; t < trials; ++t) sum += value(t);
    const double mean = sum / n;
    double ss = 0.0;
    for (std::size_t t = 0; t < trials; ++t) ss += (value(t) - mean) * (value(t) - mean);
    const double sem = trials > 1 ? std::sqrt(ss / (n - 1.0) / n) : 0.0;
    return std::pair{mean, sem};
  };
  for (std::size_t m = 0; m < kMethods; ++m) {
    for (std::size_t k = 0; k < s; ++k) {
      ScatterRow row;
      row.method = kScatterMethods[m];
      row.sensors = static_cast<int>(k + 1);
      std::tie(row.mean, row.sem) = mean_sem([&](std::size_t t) { return cumulative[m][t * s + k]; });
      std::tie(row.paired_diff_vs_mi, row.paired_sem_vs_mi) =
          mean_sem([&](std::size_t t) { return cumulative[m][t * s + k] - cumulative[mi_index][t * s + k]; });
      result.rows.push_back(row);
    }
  }
  result.cumulative = std::move(cumulative);
  for (const auto& flags : repeated)
    result.trials_with_repeated_observations.push_back(
        static_cast<int>(std::count(flags.begin(), flags.end(), 1)));
  return result;
}

}  // namespace covernet::core
