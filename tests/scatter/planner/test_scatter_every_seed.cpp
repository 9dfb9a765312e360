// `covernet plan-scatter` must finish for every seed: 200 seeds x 1,000
// trials, for both paper settings (alpha (0.3, 0.2) and (0.4, 0.4), 12
// sensors) and with every candidate taken (25 sensors), through the same
// library call the command makes. Before repeated landings got a nugget,
// some seeds aborted with "IncrementalCholesky: covariance is not positive
// definite". Split into shards of seeds so that ctest spreads them over cores.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iterator>
#include <string>
#include <tuple>

#include "scatter/planner/scatter_experiment.hpp"

namespace {
using namespace covernet::core;

constexpr int kSeeds = 200;
constexpr int kShards = 20;  // 10 seeds each
constexpr int kSeedsPerShard = kSeeds / kShards;
static_assert(kSeeds % kShards == 0);

struct Setting {
  double alpha_x, alpha_y;
  int sensors;
};
constexpr Setting kSettings[] = {{0.3, 0.2, 12}, {0.4, 0.4, 12}, {0.3, 0.2, 25}, {0.4, 0.4, 25}};

class ScatterEverySeed : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(ScatterEverySeed, PlanScatterCompletes) {
  const Setting& s = kSettings[std::get<0>(GetParam())];
  const int shard = std::get<1>(GetParam());
  // plan-scatter's defaults (5 x 5 grid, the default quadrature, E[delta]) with
  // --alpha, --sensors, --trials 1000 and --seed.
  ScatterConfig c;
  c.alpha_x = s.alpha_x;
  c.alpha_y = s.alpha_y;
  c.sensors = s.sensors;
  c.trials = 1000;
  c.threads = 1;  // ctest runs the shards in parallel
  for (int seed = 1 + shard * kSeedsPerShard; seed <= (shard + 1) * kSeedsPerShard; ++seed) {
    c.seed = static_cast<std::uint64_t>(seed);
    ScatterResult r;
    ASSERT_NO_THROW(r = run_scatter_experiment(c)) << "seed " << seed;
    ASSERT_EQ(r.rows.size(), 3u * static_cast<std::size_t>(s.sensors)) << "seed " << seed;
    for (const ScatterRow& row : r.rows) {
      ASSERT_TRUE(std::isfinite(row.mean) && std::isfinite(row.sem))
          << "seed " << seed << ", " << to_string(row.method) << " at " << row.sensors;
    }
  }
}

std::string shard_name(const ::testing::TestParamInfo<std::tuple<int, int>>& info) {
  const Setting& s = kSettings[std::get<0>(info.param)];
  const int shard = std::get<1>(info.param);
  auto digits = [](double a) { return std::to_string(static_cast<int>(std::lround(a * 10))); };
  return "alpha0" + digits(s.alpha_x) + "_0" + digits(s.alpha_y) + "_sensors" + std::to_string(s.sensors) +
         "_seeds" + std::to_string(1 + shard * kSeedsPerShard) + "to" +
         std::to_string((shard + 1) * kSeedsPerShard);
}

INSTANTIATE_TEST_SUITE_P(Seeds, ScatterEverySeed,
                         ::testing::Combine(::testing::Range(0, static_cast<int>(std::size(kSettings))),
                                            ::testing::Range(0, kShards)),
                         shard_name);

}  // namespace
