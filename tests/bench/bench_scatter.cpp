// One scattering step (a sensor lands, then sigma^2_{p|A} and sigma^2_{p|A-bar}
// for the next landing) with the incremental Cholesky state against naive
// refactorisation of both conditioning sets, for 25, 400 and 2,500
// candidates and 12, 50 and 200 sensors. The floored kernel max(K, 0.01) is
// indefinite beyond the paper's 5x5 grid, so the large sets use floor 0.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "scatter/planner/scatter_experiment.hpp"
#include "scatter/planner/scatter_gp.hpp"

namespace {
using namespace covernet::core;

std::vector<ScatterPoint> landings(int grid, int sensors) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.0, grid - 1.0);
  std::vector<ScatterPoint> out;
  for (int i = 0; i < sensors + 1; ++i) out.emplace_back(u(rng), u(rng));
  return out;
}

RbfKernel kernel_for(int grid) { return grid <= 5 ? RbfKernel{} : RbfKernel{1.0, 0.0}; }

// A whole run of `sensors` drops, each followed by the realised delta of the next.
void BM_ScatterIncremental(benchmark::State& state) {
  const int grid = static_cast<int>(state.range(0));
  const int sensors = static_cast<int>(state.range(1));
  const auto v = scatter_grid(grid, 1.0);
  const auto drops = landings(grid, sensors);
  for (auto _ : state) {
    ScatterGp gp(v, kernel_for(grid));
    double sum = 0.0;
    for (int i = 0; i < sensors; ++i) {
      gp.place(drops[static_cast<std::size_t>(i)]);
      sum += gp.realised_delta(drops[static_cast<std::size_t>(i) + 1]);
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["candidates"] = static_cast<double>(v.size());
}

// The same run, rebuilding K_AA and K_{A-bar A-bar} and factorising them from
// scratch at every drop (initial factorisation of V included in both).
void BM_ScatterNaive(benchmark::State& state) {
  const int grid = static_cast<int>(state.range(0));
  const int sensors = static_cast<int>(state.range(1));
  const auto v = scatter_grid(grid, 1.0);
  const auto drops = landings(grid, sensors);
  const RbfKernel k = kernel_for(grid);
  for (auto _ : state) {
    ScatterGp gp(v, k);  // only for nearest_unselected bookkeeping
    std::vector<ScatterPoint> placed;
    double sum = 0.0;
    for (int i = 0; i < sensors; ++i) {
      gp.place(drops[static_cast<std::size_t>(i)]);
      placed.push_back(drops[static_cast<std::size_t>(i)]);
      const ScatterPoint& p = drops[static_cast<std::size_t>(i) + 1];
      const std::size_t c = gp.nearest_unselected(p);
      std::vector<ScatterPoint> rest;
      for (const std::size_t o : gp.unselected())
        if (o != c) rest.push_back(v[o]);
      sum +=
          0.5 * std::log(naive_conditional_variance(k, p, placed) / naive_conditional_variance(k, p, rest));
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["candidates"] = static_cast<double>(v.size());
}

void scatter_sizes(benchmark::internal::Benchmark* b) {
  for (const int grid : {5, 20, 50}) {
    for (const int sensors : {12, 50, 200}) {
      if (sensors <= grid * grid / 2) b->Args({grid, sensors});
    }
  }
}

// The naive 2,500-candidate runs refactorise a 2,500 x 2,500 matrix per drop
// (about 0.3 s each): 12 drops once; 50 and 200 drops are skipped (> 2 s).
void naive_sizes(benchmark::internal::Benchmark* b) {
  for (const int grid : {5, 20}) {
    for (const int sensors : {12, 50, 200}) {
      if (sensors <= grid * grid / 2) b->Args({grid, sensors});
    }
  }
}

}  // namespace

BENCHMARK(BM_ScatterIncremental)->Apply(scatter_sizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScatterNaive)->Apply(naive_sizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScatterNaive)->Args({50, 12})->Iterations(1)->Unit(benchmark::kMillisecond);
