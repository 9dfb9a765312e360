// What the method guarantees on the paper's maps (docs/model.md#rope-placement): every plan of
// either method passes the independent checker, every camera can move
// (1 - q)·r_d along its ropes, and q = 0.25 on the 4 m grid leaves every
// monitoring point its own merged point (proposed method). The ranking
// against the paper is reported in docs/reproduction.md, not asserted.
#include <gtest/gtest.h>

#include "ropeway/planner/plan_json.hpp"
#include "ropeway/planner/ropeway_maps.hpp"

using namespace covernet::core;

namespace {

TEST(RopewayReproduction, EveryPlanOnBothMapsMeetsTheGuarantees) {
  for (const auto& [name, points] :
       {std::pair{"grid", ropeway_grid_map()}, std::pair{"trail", ropeway_trail_map()}}) {
    for (double q : {1.0, 0.75, 0.5, 0.25}) {
      for (const std::string method : {"proposed", "kmeans"}) {
        RopeParameters p;
        p.q = q;
        const PlanReport r = make_plan_report(method, points, p);
        const std::string what = std::string(name) + " " + method + " q=" + std::to_string(q);
        EXPECT_TRUE(r.violations.empty()) << what << ": " << (r.violations.empty() ? "" : r.violations[0]);
        EXPECT_GE(r.metrics.movable_min, (1.0 - q) * p.rd - 1e-9) << what;
        EXPECT_EQ(r.metrics.n_cameras, r.metrics.n_ropes) << what;
      }
    }
  }
}

TEST(RopewayReproduction, QuarterOnTheGridKeepsEveryPointItsOwnMergedPoint) {
  const auto points = ropeway_grid_map();
  RopeParameters p;
  p.q = 0.25;
  const PlanReport r = make_plan_report("proposed", points, p);
  std::size_t non_empty = 0;
  for (const auto& m : r.plan.merged_points) {
    if (m.members.empty()) continue;
    ++non_empty;
    ASSERT_EQ(m.members.size(), 1u);
    EXPECT_EQ(m.position, points[m.members[0]]);
  }
  EXPECT_EQ(non_empty, points.size());
  EXPECT_DOUBLE_EQ(r.metrics.movable_mean, 10.0);
}

}  // namespace
