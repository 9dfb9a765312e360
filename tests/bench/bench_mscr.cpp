// MSCR updates per second, incremental against a full recomputation, at depths 5, 8, 10.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <random>
#include <vector>

#include "core/mscr/mscr_accumulator.hpp"

namespace {
using covernet::core::BlockGrid;
using covernet::core::BlockIndex;
using covernet::core::MscrAccumulator;

std::vector<BlockIndex> random_blocks(int depth, std::size_t n) {
  std::mt19937_64 rng(42);
  std::uniform_int_distribution<std::uint32_t> cell(0, BlockGrid::blocks_per_edge(depth) - 1);
  std::vector<BlockIndex> out(n);
  for (auto& b : out) b = {depth, cell(rng), cell(rng)};
  return out;
}

// Every update is a block never sensed before: the O(N) walk up the levels.
void BM_MscrNewBlock(benchmark::State& state) {
  const int depth = static_cast<int>(state.range(0));
  std::vector<BlockIndex> all;
  const std::uint32_t edge = BlockGrid::blocks_per_edge(depth);
  for (std::uint32_t r = 0; r < edge; ++r)
    for (std::uint32_t c = 0; c < edge; ++c) all.push_back({depth, c, r});
  std::shuffle(all.begin(), all.end(), std::mt19937_64(7));
  auto acc = std::make_unique<MscrAccumulator>(depth);
  std::size_t i = 0;
  for (auto _ : state) {
    if (i == all.size()) {
      state.PauseTiming();
      acc = std::make_unique<MscrAccumulator>(depth);
      i = 0;
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(acc->add(all[i++]));
  }
  state.SetItemsProcessed(state.iterations());
}

// Mostly duplicates once the grid fills: the O(1) early exit.
void BM_MscrIncremental(benchmark::State& state) {
  const int depth = static_cast<int>(state.range(0));
  const auto blocks = random_blocks(depth, 4096);
  MscrAccumulator acc(depth);
  std::size_t i = 0;
  for (auto _ : state) {
    acc.add(blocks[i++ & 4095]);
    benchmark::DoNotOptimize(acc.mscr());
  }
  state.SetItemsProcessed(state.iterations());
}

// Baseline: every update recomputes Q from all blocks sensed so far (256 of them).
void BM_MscrNaive(benchmark::State& state) {
  const int depth = static_cast<int>(state.range(0));
  const auto blocks = random_blocks(depth, 256);
  const std::vector<double> weights(static_cast<std::size_t>(depth), 1.0 / depth);
  for (auto _ : state) benchmark::DoNotOptimize(covernet::core::naive_mscr(depth, blocks, weights));
  state.SetItemsProcessed(state.iterations());
}
}  // namespace

BENCHMARK(BM_MscrNewBlock)->Arg(5)->Arg(8)->Arg(10);
BENCHMARK(BM_MscrIncremental)->Arg(5)->Arg(8)->Arg(10);
BENCHMARK(BM_MscrNaive)->Arg(5)->Arg(8)->Arg(10);
