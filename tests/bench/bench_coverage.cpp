// Exact coverage evaluation, in point-segment pairs per second, for scenes of
// 100 x 1,000 up to 1,000 x 10,000; and interval union insertion rates for
// random and time-ordered (online) arrival.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/coverage/coverage_evaluator.hpp"
#include "core/coverage/interval_union.hpp"

namespace {
using covernet::core::CoverageEvaluator;
using covernet::core::IntervalUnion;
using covernet::core::MotionSegment;
using covernet::core::TimeInterval;
using covernet::core::Vec3;

constexpr double kField = 200.0;  // m; with r = 20 a segment covers a few % of the points
constexpr double kRange = 20.0;

std::vector<Vec3> random_points(std::size_t n) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> x(0.0, kField);
  std::vector<Vec3> out(n);
  for (auto& p : out) p = {x(rng), x(rng), 0.0};
  return out;
}

// One camera's random walk: 5 m legs at 1 m/s, turning at random.
std::vector<MotionSegment> random_walk(std::size_t n) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> angle(0.0, 6.283185307179586);
  std::vector<MotionSegment> out;
  out.reserve(n);
  Vec3 p{kField / 2, kField / 2, 0.0};
  double t = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = angle(rng);
    Vec3 q{std::clamp(p.x + 5.0 * std::cos(a), 0.0, kField), std::clamp(p.y + 5.0 * std::sin(a), 0.0, kField),
           0.0};
    out.push_back({t, t + 5.0, p, q});
    p = q;
    t += 5.0;
  }
  return out;
}

void BM_CoverageEvaluation(benchmark::State& state) {
  const auto points = random_points(static_cast<std::size_t>(state.range(0)));
  const auto segments = random_walk(static_cast<std::size_t>(state.range(1)));
  const double horizon = segments.back().t_end;
  for (auto _ : state) {
    CoverageEvaluator evaluator(points);
    evaluator.add_segments(segments, kRange);
    benchmark::DoNotOptimize(evaluator.coverage(horizon));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0) * state.range(1));
  state.SetLabel("items = point-segment pairs");
}

std::vector<TimeInterval> random_intervals(std::size_t n, bool sorted) {
  std::mt19937_64 rng(3);
  const double span = static_cast<double>(n);  // about one interval per second
  std::uniform_real_distribution<double> start(0.0, span);
  std::exponential_distribution<double> length(1.0);
  std::vector<TimeInterval> out(n);
  for (auto& i : out) {
    i.begin = start(rng);
    i.end = i.begin + length(rng);
  }
  if (sorted) std::sort(out.begin(), out.end(), [](auto a, auto b) { return a.begin < b.begin; });
  return out;
}

void insert_all(benchmark::State& state, bool sorted) {
  const auto intervals = random_intervals(static_cast<std::size_t>(state.range(0)), sorted);
  for (auto _ : state) {
    IntervalUnion u;
    for (const auto& i : intervals) u.insert(i);
    benchmark::DoNotOptimize(u.measure());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_IntervalUnionInsertRandom(benchmark::State& state) { insert_all(state, false); }
void BM_IntervalUnionInsertTimeOrdered(benchmark::State& state) { insert_all(state, true); }
}  // namespace

BENCHMARK(BM_CoverageEvaluation)
    ->Args({100, 1'000})
    ->Args({100, 10'000})
    ->Args({1'000, 10'000})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IntervalUnionInsertRandom)->Arg(1'000)->Arg(100'000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IntervalUnionInsertTimeOrdered)->Arg(1'000)->Arg(100'000)->Unit(benchmark::kMicrosecond);
