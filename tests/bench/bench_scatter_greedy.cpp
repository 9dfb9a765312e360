// The greedy planners' whole runs: `sensors` drops on a grid x grid candidate
// set, each target chosen by the planner, each landing drawn from the
// paper's landing model (alpha 0.3, 0.2) on fixed draws. SMI lazy (CELF)
// against the plain argmax over every open target, and MI lazy against
// plain greedy, in the same run; the counters give the targets evaluated.
// Large sets use floor 0 (the floored kernel is indefinite beyond 5 x 5).
// Also the shared floor of both (the candidates' factorisation) and the
// scatter ground station's per-drop re-plan.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <random>
#include <vector>

#include "scatter/planner/lattice_rule.hpp"
#include "scatter/planner/mi_greedy.hpp"
#include "scatter/planner/scatter_experiment.hpp"
#include "scatter/planner/scatter_gp.hpp"
#include "scatter/planner/scatter_target_chooser.hpp"
#include "scatter/planner/smi_planner.hpp"

namespace {
using namespace covernet::core;

RbfKernel kernel_for(int grid) { return grid <= 5 ? RbfKernel{} : RbfKernel{1.0, 0.0}; }

LandingModel landing_for(int grid) { return {0.3, 0.2, 0.01, default_scatter_start(grid, 1.0)}; }

std::vector<Eigen::Vector2d> draws(int sensors) {
  std::mt19937_64 rng(23);
  std::normal_distribution<double> n;
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < sensors; ++i) out.emplace_back(n(rng), n(rng));
  return out;
}

// One run; choose(gp) picks each target after the first (the centre).
template <class Choose>
void run(int grid, int sensors, const Choose& choose) {
  const auto v = scatter_grid(grid, 1.0);
  const LandingModel landing = landing_for(grid);
  const auto z = draws(sensors);
  ScatterGp gp(v, kernel_for(grid));
  for (int k = 0; k < sensors; ++k) {
    const std::size_t target = k == 0 ? centre_candidate(v) : choose(gp);
    gp.place(landing.landing(v[target], z[static_cast<std::size_t>(k)]));
  }
}

void BM_SmiGreedy(benchmark::State& state, bool lazy) {
  const int grid = static_cast<int>(state.range(0));
  const int sensors = static_cast<int>(state.range(1));
  const auto v = scatter_grid(grid, 1.0);
  std::size_t evaluations = 0;
  for (auto _ : state) {
    // The nodes' kernel to every candidate is part of planning, so timed.
    auto nodes = std::make_shared<const SmiNodes>(v, kernel_for(grid), landing_for(grid), 7);
    SmiPlanner smi(nodes, SmiObjective::expected_delta);
    run(grid, sensors, [&](const ScatterGp& gp) { return lazy ? smi.next(gp) : smi.next_plain(gp); });
    evaluations = smi.evaluations();
  }
  state.counters["candidates"] = static_cast<double>(v.size());
  state.counters["evaluations"] = static_cast<double>(evaluations);
}

// SMI with the default expectation rule (the 144-point lattice) and the
// default locality: from 1,000 candidates each node is conditioned on its
// neighbourhood (smi_local.hpp), below on every candidate. `local_from` 1
// forces the local formulation on a smaller set, so that it can be timed
// against the exact lazy planner on a case both finish.
void BM_SmiLattice(benchmark::State& state, bool lazy, std::size_t local_from) {
  const int grid = static_cast<int>(state.range(0));
  const int sensors = static_cast<int>(state.range(1));
  const auto v = scatter_grid(grid, 1.0);
  const SmiLocality locality{kDefaultSmiTolerance, local_from};
  std::size_t evaluations = 0;
  bool local = false;
  for (auto _ : state) {
    auto nodes =
        std::make_shared<const SmiNodes>(v, kernel_for(grid), landing_for(grid),
                                         fibonacci_lattice_normal_2d(kDefaultSmiLatticePoints), locality);
    SmiPlanner smi(nodes, SmiObjective::expected_delta);
    run(grid, sensors, [&](const ScatterGp& gp) { return lazy ? smi.next(gp) : smi.next_plain(gp); });
    evaluations = smi.evaluations();
    local = nodes->local();
    if (smi.local_variances())
      state.counters["nodes_computed"] = static_cast<double>(smi.local_variances()->nodes_computed());
  }
  state.counters["candidates"] = static_cast<double>(v.size());
  state.counters["evaluations"] = static_cast<double>(evaluations);
  state.counters["local"] = local ? 1.0 : 0.0;
}

// The naive exact SMI at field scale, where neither exact planner finishes
// (the batched one needs the 2,500 x 360,000 kernel matrix, 7.2 GB): the
// plain argmax evaluates every open target every step, each node by two
// solves and a precision diagonal with the factor of K_UU
// (reference_expected_gain). This times `targets` such evaluations on the
// state after the centre drop; per_target_s times the run's evaluations
// (sum over steps 2..sensors of the open targets) is the plain run's time.
void BM_SmiNaiveTargets(benchmark::State& state) {
  const int grid = static_cast<int>(state.range(0));
  const int targets = static_cast<int>(state.range(1));
  const auto v = scatter_grid(grid, 1.0);
  const auto rule = fibonacci_lattice_normal_2d(kDefaultSmiLatticePoints);
  ScatterGp gp(v, kernel_for(grid));
  gp.place(landing_for(grid).landing(v[centre_candidate(v)], draws(1)[0]));
  double sum = 0.0;
  for (auto _ : state) {
    for (int t = 0; t < targets; ++t) {
      const std::size_t target =
          gp.unselected()[static_cast<std::size_t>(t) * gp.unselected().size() / targets];
      sum += reference_expected_gain(gp, landing_for(grid), rule, target, SmiObjective::expected_delta);
    }
  }
  benchmark::DoNotOptimize(sum);
  state.counters["candidates"] = static_cast<double>(v.size());
  state.counters["per_target_s"] =
      benchmark::Counter(static_cast<double>(targets),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_MiGreedy(benchmark::State& state, bool lazy) {
  const int grid = static_cast<int>(state.range(0));
  const int sensors = static_cast<int>(state.range(1));
  for (auto _ : state) {
    LazyGreedyMi mi;
    run(grid, sensors, [&](const ScatterGp& gp) { return lazy ? mi.next(gp) : greedy_mi_target(gp); });
  }
  state.counters["candidates"] = static_cast<double>(grid * grid);
}

}  // namespace

BENCHMARK_CAPTURE(BM_SmiGreedy, lazy, true)
    ->Args({5, 12})
    ->Args({10, 12})
    ->Args({10, 50})
    ->Args({20, 12})
    ->Args({20, 50})
    ->ArgNames({"grid", "sensors"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SmiGreedy, plain, false)
    ->Args({5, 12})
    ->Args({10, 12})
    ->Args({10, 50})
    ->ArgNames({"grid", "sensors"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SmiGreedy, plain, false)
    ->Args({20, 12})
    ->ArgNames({"grid", "sensors"})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SmiLattice, lazy, true, kDefaultSmiLocalFrom)
    ->Args({20, 50})
    ->Args({50, 12})
    ->Args({50, 200})
    ->ArgNames({"grid", "sensors"})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SmiLattice, local_lazy, true, 1)
    ->Args({20, 50})
    ->ArgNames({"grid", "sensors"})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SmiLattice, local_plain, false, 1)
    ->Args({20, 50})
    ->Args({50, 12})
    ->ArgNames({"grid", "sensors"})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SmiNaiveTargets)
    ->Args({50, 4})
    ->ArgNames({"grid", "targets"})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MiGreedy, lazy, true)
    ->Args({5, 12})
    ->Args({20, 50})
    ->Args({50, 12})
    ->Args({50, 200})
    ->ArgNames({"grid", "sensors"})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MiGreedy, plain, false)
    ->Args({5, 12})
    ->Args({20, 50})
    ->Args({50, 12})
    ->Args({50, 200})  // about 3 minutes: the 100x the issue asks is against this row
    ->ArgNames({"grid", "sensors"})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

namespace {
// The floor of every exact greedy run on `grid` x `grid` candidates: the
// factor of the candidates' K_VV (n^3/3 flops), which the naive and the lazy
// planners share and SMI's local path never builds.
void BM_ScatterGpSetup(benchmark::State& state) {
  const int grid = static_cast<int>(state.range(0));
  const auto v = scatter_grid(grid, 1.0);
  for (auto _ : state) {
    ScatterGp gp(v, kernel_for(grid));
    benchmark::DoNotOptimize(gp.others_factor().lower().data());
  }
  state.counters["candidates"] = static_cast<double>(v.size());
}

// The scatter ground station's re-plan: ScatterTargetChooser::next, what
// ScatterPlannerAgent times per commanded drop (summary.json's replan_*),
// over a whole run of `sensors` drops; the landings between re-plans are not
// timed. ms_per_replan is the mean over the run's re-plans.
void BM_ScatterStationReplan(benchmark::State& state, ScatterMethod method) {
  const int grid = static_cast<int>(state.range(0));
  const int sensors = static_cast<int>(state.range(1));
  const auto v = scatter_grid(grid, 1.0);
  const LandingModel landing = landing_for(grid);
  const auto z = draws(sensors);
  double replan_s = 0.0;
  std::size_t replans = 0;
  for (auto _ : state) {
    state.PauseTiming();
    ScatterGp gp(v, kernel_for(grid));
    state.ResumeTiming();
    ScatterTargetChooser chooser(
        method, v, kernel_for(grid), {landing},
        smi_expectation_rule(kDefaultSmiLatticePoints, 0, kDefaultSmiQuadratureOrder), 1);
    for (int k = 0; k < sensors; ++k) {
      const auto started = std::chrono::steady_clock::now();
      const std::size_t target = chooser.next(gp, 0, static_cast<std::size_t>(k), {});
      replan_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      ++replans;
      state.PauseTiming();
      gp.place(landing.landing(v[target], z[static_cast<std::size_t>(k)]));
      state.ResumeTiming();
    }
  }
  state.counters["candidates"] = static_cast<double>(v.size());
  state.counters["ms_per_replan"] = 1e3 * replan_s / static_cast<double>(replans);
}
}  // namespace

BENCHMARK(BM_ScatterGpSetup)->Arg(5)->Arg(20)->Arg(50)->ArgNames({"grid"})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ScatterStationReplan, smi, ScatterMethod::smi)
    ->Args({5, 12})
    ->Args({10, 50})
    ->ArgNames({"grid", "sensors"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ScatterStationReplan, mi, ScatterMethod::mi)
    ->Args({5, 12})
    ->Args({10, 50})
    ->ArgNames({"grid", "sensors"})
    ->Unit(benchmark::kMillisecond);
