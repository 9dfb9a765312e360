#include "core/coverage/coverage_evaluator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/coverage/camera_trajectory.hpp"

using covernet::core::CameraPath;
using covernet::core::CameraTrajectory;
using covernet::core::coverage_ratios;
using covernet::core::CoverageEvaluator;
using covernet::core::MotionSegment;
using covernet::core::RepeatMode;
using covernet::core::time_in_range;
using covernet::core::Vec3;
using covernet::core::Waypoint;

namespace {
// Paper Fig. 1: six points 5 m apart on a line; one camera back and forth
// between point 1 and point 6 at 1 m/s; r = 8 m.
std::vector<Vec3> fig1_points() {
  std::vector<Vec3> p;
  for (int i = 0; i < 6; ++i) p.push_back({5.0 * i, 0, 0});
  return p;
}

CameraPath fig1_camera(double horizon) {
  CameraTrajectory t({{{0, 0, 0}, 0.0, {}}, {{25, 0, 0}, 0.0, {}}}, 1.0, RepeatMode::back_and_forth);
  return {8.0, t.segments(horizon)};
}
}  // namespace

TEST(TimeInRange, EntersAndLeavesTheBall) {
  // Along x from -10 to 10 in 20 s past a point at the origin, r = 5.
  const MotionSegment s{0, 20, {-10, 0, 0}, {10, 0, 0}};
  const auto interval = time_in_range(s, {0, 0, 0}, 5.0);
  ASSERT_TRUE(interval);
  EXPECT_NEAR(interval->begin, 5.0, 1e-12);
  EXPECT_NEAR(interval->end, 15.0, 1e-12);
}

TEST(TimeInRange, ClippedToTheSegment) {
  const MotionSegment s{100, 110, {0, 0, 0}, {10, 0, 0}};
  const auto interval = time_in_range(s, {0, 0, 0}, 3.0);
  ASSERT_TRUE(interval);
  EXPECT_EQ(interval->begin, 100.0);
  EXPECT_NEAR(interval->end, 103.0, 1e-12);
  EXPECT_FALSE(time_in_range(s, {50, 0, 0}, 3.0));
}

TEST(TimeInRange, StationarySegmentCoversAllOrNothing) {
  const MotionSegment hover{2, 7, {1, 1, 0}, {1, 1, 0}};
  const auto inside = time_in_range(hover, {1, 2, 0}, 1.5);
  ASSERT_TRUE(inside);
  EXPECT_EQ(inside->begin, 2.0);
  EXPECT_EQ(inside->end, 7.0);
  EXPECT_FALSE(time_in_range(hover, {1, 5, 0}, 1.5));
}

// cover(u, t) needs distance < r strictly.
TEST(TimeInRange, HoveringExactlyAtRangeNeverCovers) {
  const MotionSegment hover{0, 100, {8, 0, 0}, {8, 0, 0}};
  EXPECT_FALSE(time_in_range(hover, {0, 0, 0}, 8.0));
  const MotionSegment hover3d{0, 100, {3, 4, 12}, {3, 4, 12}};  // distance 13
  EXPECT_FALSE(time_in_range(hover3d, {0, 0, 0}, 13.0));
  EXPECT_TRUE(time_in_range(hover3d, {0, 0, 0}, std::nextafter(13.0, 14.0)));
}

TEST(TimeInRange, TangentPassTouchesForAnInstantOnly) {
  // Passes the origin at closest distance exactly 8.
  const MotionSegment s{0, 20, {-10, 8, 0}, {10, 8, 0}};
  EXPECT_FALSE(time_in_range(s, {0, 0, 0}, 8.0));
  // Arriving exactly at the ball's surface and stopping there covers nothing either.
  const MotionSegment arrive{0, 10, {20, 0, 0}, {8, 0, 0}};
  EXPECT_FALSE(time_in_range(arrive, {0, 0, 0}, 8.0));
}

TEST(TimeInRange, ZeroDurationSegmentCoversNothing) {
  EXPECT_FALSE(time_in_range({5, 5, {0, 0, 0}, {0, 0, 0}}, {0, 0, 0}, 1.0));
}

TEST(CoverageEvaluator, PaperFig1CoverageRatiosAreExact) {
  // Closed forms: point k is within 8 m during 16, 26, 32, 32, 26, 16 s of each 50 s period.
  const std::vector<double> expected = {0.32, 0.52, 0.64, 0.64, 0.52, 0.32};
  for (double horizon : {50.0, 100.0, 500.0, 5000.0}) {
    const auto c = coverage_ratios(fig1_points(), {fig1_camera(horizon)}, horizon);
    ASSERT_EQ(c.size(), 6u);
    for (std::size_t i = 0; i < 6; ++i) EXPECT_NEAR(c[i], expected[i], 1e-9) << "point " << i + 1;
  }
}

TEST(CoverageEvaluator, ThreeDimensionalCameraAboveTheGround) {
  // A camera 6 m above ground flies along x from -20 to 20 in 40 s; r = 10, so a
  // ground point at the origin is seen while x² + 36 < 100, |x| < 8: 16 s of 40.
  CoverageEvaluator evaluator({{0, 0, 0}, {0, 0, 6}, {0, 20, 0}});
  evaluator.add_segment({0, 40, {-20, 0, 6}, {20, 0, 6}}, 10.0);
  const auto c = evaluator.coverage(40.0);
  EXPECT_NEAR(c[0], 0.4, 1e-12);
  EXPECT_NEAR(c[1], 0.5, 1e-12);  // at flight height: |x| < 10
  EXPECT_EQ(c[2], 0.0);
  const auto pieces = evaluator.covered(0).pieces();
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_NEAR(pieces[0].begin, 12.0, 1e-12);
  EXPECT_NEAR(pieces[0].end, 28.0, 1e-12);
}

TEST(CoverageEvaluator, OverlappingCamerasAreNotCountedTwice) {
  // Two cameras hovering on the same point for overlapping times: union 0..30.
  CoverageEvaluator evaluator({{0, 0, 0}});
  evaluator.add_segment({0, 20, {1, 0, 0}, {1, 0, 0}}, 5.0);
  evaluator.add_segment({10, 30, {0, 1, 0}, {0, 1, 0}}, 5.0);
  EXPECT_NEAR(evaluator.coverage(60.0)[0], 0.5, 1e-12);
}

TEST(CoverageEvaluator, TimeBeyondTheHorizonIsIgnored) {
  CoverageEvaluator evaluator({{0, 0, 0}});
  evaluator.add_segment({0, 100, {0, 0, 0}, {0, 0, 0}}, 1.0);
  EXPECT_DOUBLE_EQ(evaluator.coverage(50.0)[0], 1.0);
}

TEST(CoverageEvaluator, RejectsBadRangeAndHorizon) {
  CoverageEvaluator evaluator({{0, 0, 0}});
  EXPECT_THROW(evaluator.add_segment({0, 1, {0, 0, 0}, {0, 0, 0}}, 0.0), std::invalid_argument);
  EXPECT_THROW(evaluator.coverage(0.0), std::invalid_argument);
}

// Property: the exact ratio agrees with fine time sampling of the definition
// cover(u, t) = [some camera at distance < r] for random multi-camera scenes.
class CoverageProperty : public ::testing::TestWithParam<int> {};

TEST_P(CoverageProperty, MatchesFineSampling) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(GetParam()));
  std::uniform_real_distribution<double> coord(0.0, 40.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const bool three_d = GetParam() % 2 == 0;
  const auto random_point = [&]() -> Vec3 {
    return {coord(rng), coord(rng), three_d ? coord(rng) / 4.0 : 0.0};
  };

  std::vector<Vec3> points(8);
  for (auto& p : points) p = random_point();
  std::vector<CameraTrajectory> trajectories;
  std::vector<CameraPath> cameras;
  const double horizon = 200.0;
  for (int k = 0; k < 3; ++k) {
    std::vector<Waypoint> w(3 + static_cast<std::size_t>(k));
    for (auto& p : w) {
      p.position = random_point();
      if (unit(rng) < 0.3) p.dwell = 10.0 * unit(rng);
    }
    trajectories.emplace_back(w, 0.5 + 2.0 * unit(rng), static_cast<RepeatMode>(k));
    cameras.push_back({3.0 + 10.0 * unit(rng), trajectories.back().segments(horizon)});
  }
  const auto exact = coverage_ratios(points, cameras, horizon);

  const int samples = 200'000;
  for (std::size_t i = 0; i < points.size(); ++i) {
    int covered = 0;
    for (int s = 0; s < samples; ++s) {
      const double t = (s + 0.5) * horizon / samples;
      for (std::size_t k = 0; k < cameras.size(); ++k) {
        if (distance(trajectories[k].position_at(t), points[i]) < cameras[k].range) {
          ++covered;
          break;
        }
      }
    }
    // Each boundary crossing misplaces at most one sample.
    EXPECT_NEAR(exact[i], static_cast<double>(covered) / samples, 1e-3) << "point " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(RandomScenes, CoverageProperty, ::testing::Range(1, 9));
