// Seed 001's rope planners on the paper's 98-point grid and on jittered 4 m
// grids of 1,000 to 10,000 points (same density, same slope). The proposed
// method (restarts deduplicated by their first merged point, stopped once
// they cannot win; above 2,000 points only the budget's restarts) against
// growing every restart in full, the reference, in the same run; each with
// one and two worker threads. The k-means baseline on the 98-point map at
// two q and on the jittered grids, one and two threads. A rope camera's
// re-plan step after a neighbour's loss.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/dtn/memory_bundle_store.hpp"
#include "core/step/agent_roles.hpp"
#include "ropeway/rope_camera_agent.hpp"

#include "ropeway/planner/kmeans_planner.hpp"
#include "ropeway/planner/proposed_planner.hpp"
#include "ropeway/planner/ropeway_maps.hpp"

namespace {
using namespace covernet::core;

std::vector<Vec3> bench_points(std::size_t n) {
  return n == 98 ? ropeway_grid_map() : ropeway_jittered_grid(n);
}

template <ProposedPlan (*Plan)(const std::vector<Vec3>&, const RopeParameters&, unsigned)>
void proposed(benchmark::State& state) {
  const auto points = bench_points(static_cast<std::size_t>(state.range(0)));
  const auto threads = static_cast<unsigned>(state.range(1));
  RopeParameters p;
  p.q = 0.75;
  std::size_t ropes = 0;
  for (auto _ : state) {
    const ProposedPlan plan = Plan(points, p, threads);
    ropes = plan.plan.ropes.size();
    benchmark::DoNotOptimize(ropes);
  }
  state.counters["points"] = static_cast<double>(points.size());
  state.counters["ropes"] = static_cast<double>(ropes);
}

void BM_RopesProposed(benchmark::State& state) { proposed<plan_proposed>(state); }
BENCHMARK(BM_RopesProposed)
    ->ArgsProduct({{98, 1000, 3000, 10000}, {1, 2}})
    ->ArgNames({"points", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The reference at 10,000 points takes tens of seconds: once, two threads.
void BM_RopesProposedExhaustive(benchmark::State& state) { proposed<plan_proposed_exhaustive>(state); }
BENCHMARK(BM_RopesProposedExhaustive)
    ->ArgsProduct({{98, 1000, 3000}, {1, 2}})
    ->ArgNames({"points", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_RopesProposedExhaustive)
    ->Args({10000, 2})
    ->ArgNames({"points", "threads"})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_RopesKmeans(benchmark::State& state) {
  const auto points = bench_points(static_cast<std::size_t>(state.range(0)));
  RopeParameters p;
  p.q = static_cast<double>(state.range(1)) / 100.0;
  KmeansOptions options;
  options.threads = static_cast<unsigned>(state.range(2));
  std::size_t ropes = 0, k = 0;
  for (auto _ : state) {
    const KmeansPlan plan = plan_kmeans(points, p, options);
    ropes = plan.plan.ropes.size();
    k = plan.k;
    benchmark::DoNotOptimize(ropes);
  }
  state.counters["points"] = static_cast<double>(points.size());
  state.counters["ropes"] = static_cast<double>(ropes);
  state.counters["k"] = static_cast<double>(k);
}
BENCHMARK(BM_RopesKmeans)
    ->ArgsProduct({{98}, {75, 25}, {1, 2}})
    ->ArgsProduct({{1000, 3000, 10000}, {75}, {1, 2}})
    ->ArgNames({"points", "q_percent", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

namespace {
// A rope camera's re-plan after a neighbour's loss, where it happens (the
// camera's step that receives the clock's AgentLost: the shared end's dwell
// raised, the leg under way cut and continued), against the same step
// without the loss. The ground station reports when the re-plan shows there
// (coverage.json's lost[].guard_latency_s, sim time).
void BM_RopeCameraLossStep(benchmark::State& state) {
  const bool lose = state.range(0) != 0;
  RopeCameraConfig c;
  c.id = "cam0";
  c.merged = {0, 1};
  c.ends = {Vec3{0, 0, 0}, Vec3{10, 0, 0}};
  c.range = 5.0;
  c.recovery_dwell = 7.0;
  c.ropes = {{"cam0", {0, 1}}, {"cam1", {1, 2}}, {"cam2", {2, 3}}};
  c.horizon = 45.0;
  const ContactModel contacts(1);
  for (auto _ : state) {
    state.PauseTiming();
    MemoryBundleStore store;
    RopeCameraAgent agent(c, store, contacts);
    for (std::uint64_t step = 0; step < 10; ++step)
      agent.step(StepInput{step, 0.5 * static_cast<double>(step), {}});
    StepInput in{10, 5.0, {}};
    if (lose) in.inbox.push_back(Envelope{kClockSender, "cam0", 0, in.time, AgentLost{"cam1"}});
    state.ResumeTiming();
    benchmark::DoNotOptimize(agent.step(in));
  }
}
BENCHMARK(BM_RopeCameraLossStep)->Arg(0)->Arg(1)->ArgNames({"loss"})->Unit(benchmark::kMicrosecond);
}  // namespace
