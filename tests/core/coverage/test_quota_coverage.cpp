// Online per-point coverage with quotas: the seed-000 worked example driven by
// a rope camera's schedule, and exactness against brute-force time sampling.
#include "core/coverage/quota_coverage.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ropeway/planner/rope_schedule.hpp"

using namespace covernet::core;

namespace {
std::vector<MotionSegment> legs_until(const RopeSchedule& schedule, double horizon) {
  std::vector<MotionSegment> out;
  for (RopeLeg leg = schedule.first(); leg.motion.t_begin < horizon; leg = schedule.after(leg)) {
    MotionSegment m = leg.motion;
    if (m.t_end > horizon) {
      m.to = m.position_at(horizon);
      m.t_end = horizon;
    }
    out.push_back(m);
  }
  return out;
}
}  // namespace

TEST(QuotaCoverage, SeedZeroWorkedExampleFromARopeCamera) {
  // Six points 5 m apart, a camera between point 1 and point 6 at 1 m/s, r = 8 m.
  std::vector<Vec3> points;
  for (int i = 0; i < 6; ++i) points.push_back({5.0 * i, 0.0, 0.0});
  QuotaCoverage coverage(points, {0.3, 0.5, 0.6, 0.6, 0.5, 0.3});
  const RopeSchedule schedule({Vec3{0, 0, 0}, Vec3{25, 0, 0}}, 1.0, {0.0, 0.0});
  for (const MotionSegment& m : legs_until(schedule, 500.0)) coverage.add(m, 8.0);
  const std::vector<double> c = coverage.ratios(0.0, 500.0);
  const double expected[] = {0.32, 0.52, 0.64, 0.64, 0.52, 0.32};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(c[i], expected[i], 1e-12) << "point " << i + 1;
  const CoverageScores s = coverage.scores(c);
  EXPECT_NEAR(s.h1_mean, 0.49333333333333335, 1e-12);
  EXPECT_NEAR(s.h5_quota_shortfall, 0.0, 1e-12);
  // The paper rounds these to 0.029 and 0.057.
  EXPECT_NEAR(s.h3_deviation, std::sqrt(0.0008), 1e-12);
  EXPECT_NEAR(s.h4_uncovered_reduction, (2 * 0.02 / 0.7 + 2 * 0.02 / 0.5 + 2 * 0.04 / 0.4) / 6, 1e-12);
}

TEST(QuotaCoverage, WindowsSplitTheHorizon) {
  std::vector<Vec3> points{{0, 0, 0}, {12, 0, 0}};
  QuotaCoverage coverage(points, {0.5, 0.5});
  const RopeSchedule schedule({Vec3{0, 0, 0}, Vec3{25, 0, 0}}, 1.0, {5.0, 0.0});
  for (const MotionSegment& m : legs_until(schedule, 300.0)) coverage.add(m, 8.0);
  const std::vector<double> whole = coverage.ratios(0.0, 300.0);
  const std::vector<double> before = coverage.ratios(0.0, 100.0);
  const std::vector<double> after = coverage.ratios(100.0, 300.0);
  for (std::size_t u = 0; u < 2; ++u)
    EXPECT_NEAR(whole[u] * 300.0, before[u] * 100.0 + after[u] * 200.0, 1e-9);
  EXPECT_THROW(coverage.ratios(5.0, 5.0), std::invalid_argument);
  EXPECT_THROW(QuotaCoverage(points, {0.5}), std::invalid_argument);
  EXPECT_THROW(QuotaCoverage(points, {0.5, 1.5}), std::invalid_argument);
}

TEST(QuotaCoverage, ExactCoverageEqualsBruteForceSampling) {
  // Three cameras on ropes in 3-D with dwell, random points; C_u from the
  // segments against cover(u, t) sampled at 400,000 instants.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> xy(0.0, 30.0);
  std::vector<Vec3> points;
  for (int i = 0; i < 25; ++i) points.push_back({xy(rng), xy(rng), 0.3 * xy(rng)});
  const double horizon = 200.0;
  const double range = 7.0;
  const std::vector<RopeSchedule> cameras{RopeSchedule({Vec3{0, 0, 0}, Vec3{30, 5, 4}}, 1.3, {0.0, 0.0}),
                                          RopeSchedule({Vec3{5, 25, 2}, Vec3{25, 10, 8}}, 0.7, {6.0, 2.5}),
                                          RopeSchedule({Vec3{15, 15, 0}, Vec3{15, 30, 9}}, 2.0, {0.0, 11.0})};
  QuotaCoverage coverage(points, std::vector<double>(points.size(), 0.5));
  std::vector<std::vector<MotionSegment>> paths;
  for (const RopeSchedule& c : cameras) {
    paths.push_back(legs_until(c, horizon));
    for (const MotionSegment& m : paths.back()) coverage.add(m, range);
  }
  const std::vector<double> exact = coverage.ratios(0.0, horizon);

  const int samples = 400000;
  std::vector<int> hits(points.size(), 0);
  std::vector<std::size_t> at(paths.size(), 0);
  for (int k = 0; k < samples; ++k) {
    const double t = (k + 0.5) * horizon / samples;
    for (std::size_t c = 0; c < paths.size(); ++c) {
      while (paths[c][at[c]].t_end < t) ++at[c];
    }
    for (std::size_t u = 0; u < points.size(); ++u) {
      for (std::size_t c = 0; c < paths.size(); ++c) {
        if (distance(paths[c][at[c]].position_at(t), points[u]) < range) {
          ++hits[u];
          break;
        }
      }
    }
  }
  int covered_somewhat = 0;
  for (std::size_t u = 0; u < points.size(); ++u) {
    const double sampled = static_cast<double>(hits[u]) / samples;
    EXPECT_NEAR(exact[u], sampled, 2e-4) << "point " << u;
    covered_somewhat += exact[u] > 0.0 && exact[u] < 1.0;
  }
  EXPECT_GT(covered_somewhat, 5);  // the comparison is not all zeros and ones
}
