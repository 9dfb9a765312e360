// The plans both rope planners produced on the paper's maps before issue 19
// made them faster, pinned bit for bit (rope count, winning restart or k,
// and a fingerprint of every merged point's position bits, its members and
// every rope), so any speed-up is proved to change no plan; on the larger
// jittered grids the rope count must be no worse than before.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <string>

#include "ropeway/planner/kmeans_planner.hpp"
#include "ropeway/planner/plan_json.hpp"
#include "ropeway/planner/proposed_planner.hpp"
#include "ropeway/planner/ropeway_maps.hpp"

using namespace covernet::core;

namespace {

// FNV-1a over the plan's exact content.
std::uint64_t fingerprint(const RopePlan& plan) {
  std::uint64_t h = 14695981039346656037ULL;
  const auto mix = [&h](std::uint64_t v) {
    for (int b = 0; b < 8; ++b) {
      h ^= (v >> (8 * b)) & 0xffU;
      h *= 1099511628211ULL;
    }
  };
  mix(plan.merged_points.size());
  for (const MergedPoint& m : plan.merged_points) {
    mix(std::bit_cast<std::uint64_t>(m.position.x));
    mix(std::bit_cast<std::uint64_t>(m.position.y));
    mix(std::bit_cast<std::uint64_t>(m.position.z));
    mix(m.members.size());
    for (std::size_t i : m.members) mix(i);
  }
  mix(plan.ropes.size());
  for (const Rope& r : plan.ropes) {
    mix(r.a);
    mix(r.b);
  }
  return h;
}

struct Pinned {
  const char* map;
  double q;
  const char* method;
  std::size_t ropes;
  std::size_t detail;  // proposed: winning initial point; kmeans: k
  std::uint64_t fingerprint;
};

// Measured with main at 1029a2f (before issue 19's second round of planner work).
constexpr Pinned kPinned[] = {
    {"grid", 1, "proposed", 11, 74, 0x99ce17a1884f5490ULL},
    {"grid", 1, "kmeans", 18, 8, 0x405e9a6399b57f84ULL},
    {"grid", 0.75, "proposed", 16, 50, 0x410fe8ac0e834bfbULL},
    {"grid", 0.75, "kmeans", 25, 12, 0x498b2c197b2f1e86ULL},
    {"grid", 0.5, "proposed", 30, 62, 0x3c2cc5e38a553c91ULL},
    {"grid", 0.5, "kmeans", 36, 29, 0x14b31e00a6bf083eULL},
    {"grid", 0.25, "proposed", 99, 0, 0xac0e522dfc2dc94cULL},
    {"grid", 0.25, "kmeans", 92, 72, 0x526dbe4a984f58a4ULL},
    {"trail", 1, "proposed", 12, 12, 0x8e40de3c349ce0f6ULL},
    {"trail", 1, "kmeans", 22, 9, 0xe46ff64123f3f6a6ULL},
    {"trail", 0.75, "proposed", 18, 11, 0x9ede860d9b5ab3a2ULL},
    {"trail", 0.75, "kmeans", 22, 10, 0xdf9d24b3d3e13782ULL},
    {"trail", 0.5, "proposed", 28, 16, 0x81f7e4efd7529b19ULL},
    {"trail", 0.5, "kmeans", 33, 26, 0xc35dd274e177e875ULL},
    {"trail", 0.25, "proposed", 65, 8, 0x64c378e7a18ed705ULL},
    {"trail", 0.25, "kmeans", 75, 58, 0x32fe0b880e90dc2dULL},
};

TEST(RopewayPinnedPlans, BothMethodsOnBothPaperMapsAreBitForBitTheSame) {
  for (const Pinned& pin : kPinned) {
    const auto points = std::string(pin.map) == "grid" ? ropeway_grid_map() : ropeway_trail_map();
    RopeParameters p;
    p.q = pin.q;
    const PlanReport r = make_plan_report(pin.method, points, p);
    const std::string what = std::string(pin.map) + " " + pin.method + " q=" + std::to_string(pin.q);
    const std::string key = std::string(pin.method) == "proposed" ? "initial_point" : "k";
    const auto detail = r.detail.at(key).get<std::size_t>();
    EXPECT_EQ(r.plan.ropes.size(), pin.ropes) << what;
    EXPECT_EQ(detail, pin.detail) << what;
    EXPECT_EQ(fingerprint(r.plan), pin.fingerprint) << what;
  }
}

TEST(RopewayPinnedPlans, JitteredGridsNeedNoMoreRopesThanBefore) {
  RopeParameters p;
  p.q = 0.75;
  const ProposedPlan plan = plan_proposed(ropeway_jittered_grid(1000), p, 2);
  EXPECT_LE(plan.plan.ropes.size(), 198u);
}

// Issue 19: above 2,000 points plan_proposed grows only a budget of
// restarts in full. The best of every restart, measured with main at
// 7684908 (plan_proposed_exhaustive's search) on the 3,000-point grid: 630
// ropes at q = 0.75 (restart 1,576, whose main phase leaves the fewest
// points) and 926 at q = 0.5 (restart 442, whose main phase is one of the
// shortest: only the optimistic estimate ranks it high). The 10,000-point
// grid's 2,407 takes seconds and is checked by the benchmark
// (docs/BENCHMARKS.md).
TEST(RopewayPinnedPlans, BudgetedSearchOnLargeGridsNeedsNoMoreRopesThanEveryRestart) {
  const auto points = ropeway_jittered_grid(3000);
  RopeParameters p;
  p.q = 0.75;
  EXPECT_LE(plan_proposed(points, p, 2).plan.ropes.size(), 630u);
  p.q = 0.5;
  EXPECT_LE(plan_proposed(points, p, 2).plan.ropes.size(), 926u);
}

// The k-means baseline on 1,000 points still raises k one at a time (from
// the lower bound): main at 7684908 gave k = 162 and 254 ropes.
TEST(RopewayPinnedPlans, KmeansOnTheThousandPointGridKeepsItsK) {
  RopeParameters p;
  p.q = 0.75;
  const KmeansPlan plan = plan_kmeans(ropeway_jittered_grid(1000), p);
  EXPECT_EQ(plan.k, 162u);
  EXPECT_EQ(plan.plan.ropes.size(), 254u);
}

}  // namespace
