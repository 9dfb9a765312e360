// Property: on seeded random maps (2-D and 3-D, 1 to 120 points, dense to
// sparse, varied r_d, l_max, theta, q) both methods give plans the
// independent checker accepts, with movable distance at least (1 - q)·r_d.
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "ropeway/planner/plan_json.hpp"

using namespace covernet::core;

namespace {

TEST(RopewayProperty, BothMethodsPassTheCheckerOnRandomMaps) {
  std::mt19937_64 rng(2026);
  const int sizes[] = {1, 2, 7, 25, 60, 120};
  const double extents[] = {5.0, 30.0, 120.0};
  const double qs[] = {0.0, 0.25, 0.6, 1.0};
  int cases = 0;
  for (int trial = 0; trial < 36; ++trial) {
    const int n = sizes[trial % 6];
    const double extent = extents[(trial / 6) % 3];
    const bool three_d = trial % 2 == 0;
    std::uniform_real_distribution<double> u(0.0, extent);
    std::vector<Vec3> points;
    for (int i = 0; i < n; ++i) points.push_back({u(rng), u(rng), three_d ? u(rng) / 3 : 0.0});
    if (n > 3 && trial % 5 == 0) points.push_back(points[1]);  // a duplicate point
    RopeParameters p;
    p.rd = (trial % 3 == 0) ? 5.0 : 10.0;
    p.lmax = (trial % 4 == 1) ? 4.0 : 10.0;
    p.theta = (trial % 3 == 2) ? 2.0 * std::numbers::pi / 3 : std::numbers::pi / 2;
    p.q = qs[(trial / 3) % 4];
    for (const std::string method : {"proposed", "kmeans"}) {
      const PlanReport r = make_plan_report(method, points, p, 2);
      const std::string what =
          method + " trial " + std::to_string(trial) + " n=" + std::to_string(points.size());
      ASSERT_TRUE(r.violations.empty()) << what << ": " << r.violations[0];
      EXPECT_GE(r.metrics.movable_min, (1.0 - p.q) * p.rd - 1e-9) << what;
      ++cases;
    }
  }
  EXPECT_EQ(cases, 72);
}

}  // namespace
