// Seed 001's proposed rope planner with its full restart over every initial
// point, on the paper's 98-point grid and on jittered 4 m grids of 1,000 and
// 10,000 points (same density, same slope), with one and with two worker
// threads in the same run: the ratio of the two is the parallel speed-up.
// The k-means baseline on the 98-point map for scale.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "ropeway/planner/kmeans_planner.hpp"
#include "ropeway/planner/proposed_planner.hpp"
#include "ropeway/planner/ropeway_maps.hpp"

namespace {
using namespace covernet::core;

std::vector<Vec3> bench_points(std::size_t n) {
  if (n == 98) return ropeway_grid_map();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-0.5, 0.5);
  const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  std::vector<Vec3> points;
  for (std::size_t i = 0; points.size() < n; ++i) {
    const double x = 4.0 * static_cast<double>(i % side) + jitter(rng);
    const double y = 4.0 * static_cast<double>(i / side) + jitter(rng);
    points.push_back({x, y, 10.5 * y / 32.0});
  }
  return points;
}

void BM_RopesProposed(benchmark::State& state) {
  const auto points = bench_points(static_cast<std::size_t>(state.range(0)));
  const auto threads = static_cast<unsigned>(state.range(1));
  RopeParameters p;
  p.q = 0.75;
  std::size_t ropes = 0;
  for (auto _ : state) {
    const ProposedPlan plan = plan_proposed(points, p, threads);
    ropes = plan.plan.ropes.size();
    benchmark::DoNotOptimize(ropes);
  }
  state.counters["points"] = static_cast<double>(points.size());
  state.counters["ropes"] = static_cast<double>(ropes);
}
BENCHMARK(BM_RopesProposed)
    ->ArgsProduct({{98, 1000, 10000}, {1, 2}})
    ->ArgNames({"points", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_RopesKmeans(benchmark::State& state) {
  const auto points = ropeway_grid_map();
  RopeParameters p;
  p.q = static_cast<double>(state.range(0)) / 100.0;
  for (auto _ : state) benchmark::DoNotOptimize(plan_kmeans(points, p).plan.ropes.size());
}
BENCHMARK(BM_RopesKmeans)->Arg(75)->Arg(25)->ArgName("q_percent")->Unit(benchmark::kMillisecond);

}  // namespace
