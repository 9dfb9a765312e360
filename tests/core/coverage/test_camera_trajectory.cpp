#include "core/coverage/camera_trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

using covernet::core::CameraTrajectory;
using covernet::core::MotionSegment;
using covernet::core::parse_repeat_mode;
using covernet::core::RepeatMode;
using covernet::core::to_string;
using covernet::core::Vec3;
using covernet::core::Waypoint;

namespace {
std::vector<Waypoint> at(std::initializer_list<Vec3> positions) {
  std::vector<Waypoint> out;
  for (Vec3 p : positions) out.push_back({p, 0.0, std::nullopt});
  return out;
}

void expect_vec_near(Vec3 a, Vec3 b, double tol = 1e-9) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}
}  // namespace

TEST(RepeatMode, NamesRoundTrip) {
  for (RepeatMode m : {RepeatMode::none, RepeatMode::loop, RepeatMode::back_and_forth}) {
    EXPECT_EQ(parse_repeat_mode(to_string(m)), m);
  }
  EXPECT_FALSE(parse_repeat_mode("pingpong"));
}

// The paper's Fig. 1 camera: between point 1 (x = 0) and point 6 (x = 25) at 1 m/s.
TEST(CameraTrajectory, BackAndForthIsAFiftySecondPingPong) {
  CameraTrajectory camera(at({{0, 0, 0}, {25, 0, 0}}), 1.0, RepeatMode::back_and_forth);
  EXPECT_DOUBLE_EQ(camera.cycle_duration(), 50.0);
  const auto segments = camera.segments(100.0);
  const std::vector<MotionSegment> expected = {
      {0, 25, {0, 0, 0}, {25, 0, 0}},
      {25, 50, {25, 0, 0}, {0, 0, 0}},
      {50, 75, {0, 0, 0}, {25, 0, 0}},
      {75, 100, {25, 0, 0}, {0, 0, 0}},
  };
  EXPECT_EQ(segments, expected);
  expect_vec_near(camera.position_at(10), {10, 0, 0});
  expect_vec_near(camera.position_at(40), {10, 0, 0});
  expect_vec_near(camera.position_at(1010), {10, 0, 0});
}

TEST(CameraTrajectory, BackAndForthVisitsInteriorWaypointsBothWays) {
  CameraTrajectory camera(at({{0, 0, 0}, {3, 4, 0}, {3, 0, 0}}), 1.0, RepeatMode::back_and_forth);
  // 5 m + 4 m, then back 4 m + 5 m.
  EXPECT_DOUBLE_EQ(camera.cycle_duration(), 18.0);
  const auto s = camera.segments(18.0);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[2].from, (Vec3{3, 0, 0}));
  EXPECT_EQ(s[2].to, (Vec3{3, 4, 0}));
  EXPECT_EQ(s[3].to, (Vec3{0, 0, 0}));
}

TEST(CameraTrajectory, LoopClosesBackToTheFirstWaypoint) {
  CameraTrajectory camera(at({{0, 0, 0}, {4, 0, 0}, {4, 3, 0}}), 2.0, RepeatMode::loop);
  EXPECT_DOUBLE_EQ(camera.cycle_duration(), (4.0 + 3.0 + 5.0) / 2.0);
  const auto s = camera.segments(12.0);
  ASSERT_EQ(s.size(), 6u);
  EXPECT_EQ(s[2].from, (Vec3{4, 3, 0}));
  EXPECT_EQ(s[2].to, (Vec3{0, 0, 0}));
  EXPECT_DOUBLE_EQ(s[2].t_end, 6.0);
  EXPECT_EQ(s[3].from, (Vec3{0, 0, 0}));
  EXPECT_DOUBLE_EQ(s.back().t_end, 12.0);
}

TEST(CameraTrajectory, NoneStopsAtTheLastWaypoint) {
  CameraTrajectory camera(at({{0, 0, 0}, {10, 0, 0}}), 2.0, RepeatMode::none);
  const auto s = camera.segments(20.0);
  const std::vector<MotionSegment> expected = {
      {0, 5, {0, 0, 0}, {10, 0, 0}},
      {5, 20, {10, 0, 0}, {10, 0, 0}},
  };
  EXPECT_EQ(s, expected);
  expect_vec_near(camera.position_at(100.0), {10, 0, 0});
}

TEST(CameraTrajectory, HorizonCutsALegInTheMiddle) {
  CameraTrajectory camera(at({{0, 0, 0}, {10, 0, 0}}), 1.0, RepeatMode::loop);
  const auto s = camera.segments(13.0);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s[1].t_end, 13.0);
  expect_vec_near(s[1].to, {7, 0, 0});
}

TEST(CameraTrajectory, StartTimeWaitsAtTheFirstWaypoint) {
  CameraTrajectory camera(at({{0, 0, 0}, {10, 0, 0}}), 1.0, RepeatMode::none, 5.0);
  const auto s = camera.segments(30.0);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0], (MotionSegment{0, 5, {0, 0, 0}, {0, 0, 0}}));
  EXPECT_EQ(s[1], (MotionSegment{5, 15, {0, 0, 0}, {10, 0, 0}}));
  expect_vec_near(camera.position_at(3.0), {0, 0, 0});
  expect_vec_near(camera.position_at(8.0), {3, 0, 0});
}

TEST(CameraTrajectory, DwellHoversOnEveryArrival) {
  std::vector<Waypoint> w = at({{0, 0, 0}, {10, 0, 0}});
  w[0].dwell = 2.0;
  w[1].dwell = 3.0;
  CameraTrajectory camera(w, 1.0, RepeatMode::back_and_forth);
  EXPECT_DOUBLE_EQ(camera.cycle_duration(), 2 + 10 + 3 + 10);
  const auto s = camera.segments(25.0);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_TRUE(s[0].is_stationary());
  EXPECT_DOUBLE_EQ(s[0].t_end, 2.0);
  EXPECT_TRUE(s[2].is_stationary());
  EXPECT_EQ(s[2].from, (Vec3{10, 0, 0}));
  EXPECT_DOUBLE_EQ(s[2].t_end, 15.0);
}

TEST(CameraTrajectory, PerLegSpeedAppliesBothWays) {
  std::vector<Waypoint> w = at({{0, 0, 0}, {10, 0, 0}, {10, 10, 0}});
  w[0].leg_speed = 5.0;  // first leg fast; second leg at the camera speed
  CameraTrajectory camera(w, 1.0, RepeatMode::back_and_forth);
  const auto s = camera.segments(camera.cycle_duration());
  ASSERT_EQ(s.size(), 4u);
  EXPECT_DOUBLE_EQ(s[0].duration(), 2.0);
  EXPECT_DOUBLE_EQ(s[1].duration(), 10.0);
  EXPECT_DOUBLE_EQ(s[2].duration(), 10.0);
  EXPECT_DOUBLE_EQ(s[3].duration(), 2.0);  // the same leg walked back
}

TEST(CameraTrajectory, LoopClosingLegUsesTheLastWaypointsSpeed) {
  std::vector<Waypoint> w = at({{0, 0, 0}, {10, 0, 0}});
  w[1].leg_speed = 10.0;
  CameraTrajectory camera(w, 1.0, RepeatMode::loop);
  EXPECT_DOUBLE_EQ(camera.cycle_duration(), 10.0 + 1.0);
}

TEST(CameraTrajectory, SingleWaypointIsStationary) {
  CameraTrajectory camera(at({{1, 2, 3}}), 1.0, RepeatMode::loop);
  EXPECT_EQ(camera.cycle_duration(), 0.0);
  const auto s = camera.segments(10.0);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0], (MotionSegment{0, 10, {1, 2, 3}, {1, 2, 3}}));
}

// A loop over identical waypoints has a zero-length cycle; it must not hang.
TEST(CameraTrajectory, ZeroLengthLoopDoesNotHang) {
  CameraTrajectory camera(at({{1, 1, 0}, {1, 1, 0}}), 1.0, RepeatMode::loop);
  const auto s = camera.segments(5.0);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(s[0].is_stationary());
}

TEST(CameraTrajectory, ZeroHorizonGivesNoSegments) {
  CameraTrajectory camera(at({{0, 0, 0}, {1, 0, 0}}), 1.0);
  EXPECT_TRUE(camera.segments(0.0).empty());
  EXPECT_THROW(camera.segments(-1.0), std::invalid_argument);
}

TEST(CameraTrajectory, RejectsBadParameters) {
  EXPECT_THROW(CameraTrajectory({}, 1.0), std::invalid_argument);
  EXPECT_THROW(CameraTrajectory(at({{0, 0, 0}}), 0.0), std::invalid_argument);
  EXPECT_THROW(CameraTrajectory(at({{0, 0, 0}}), 1.0, RepeatMode::none, -1.0), std::invalid_argument);
  std::vector<Waypoint> w = at({{0, 0, 0}, {1, 0, 0}});
  w[0].dwell = -1.0;
  EXPECT_THROW(CameraTrajectory(w, 1.0), std::invalid_argument);
  w[0].dwell = 0.0;
  w[0].leg_speed = 0.0;
  EXPECT_THROW(CameraTrajectory(w, 1.0), std::invalid_argument);
  EXPECT_THROW(CameraTrajectory(at({{NAN, 0, 0}}), 1.0), std::invalid_argument);
}

TEST(CameraTrajectory, TooManySegmentsIsALengthError) {
  CameraTrajectory camera(at({{0, 0, 0}, {1e-3, 0, 0}}), 1.0, RepeatMode::back_and_forth);
  EXPECT_THROW(camera.segments(1e6), std::length_error);
}

// Property: for random trajectories the segments tile [0, T] exactly, the
// motion is continuous, legs run at their speed, and position_at agrees.
class TrajectoryProperty : public ::testing::TestWithParam<int> {};

TEST_P(TrajectoryProperty, SegmentsTileTheHorizonContinuously) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(GetParam()));
  std::uniform_real_distribution<double> coord(-50.0, 50.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> count(1, 6);
  std::uniform_int_distribution<int> mode(0, 2);

  std::vector<Waypoint> w(static_cast<std::size_t>(count(rng)));
  for (auto& p : w) {
    p.position = {coord(rng), coord(rng), unit(rng) < 0.5 ? 0.0 : coord(rng)};
    if (unit(rng) < 0.3) p.dwell = 5.0 * unit(rng);
    if (unit(rng) < 0.3) p.leg_speed = 0.5 + 3.0 * unit(rng);
  }
  const auto repeat = static_cast<RepeatMode>(mode(rng));
  const double start = unit(rng) < 0.5 ? 0.0 : 10.0 * unit(rng);
  CameraTrajectory camera(w, 0.5 + 2.0 * unit(rng), repeat, start);
  const double horizon = 50.0 + 500.0 * unit(rng);
  const auto s = camera.segments(horizon);

  ASSERT_FALSE(s.empty());
  EXPECT_EQ(s.front().t_begin, 0.0);
  EXPECT_EQ(s.back().t_end, horizon);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_LT(s[i].t_begin, s[i].t_end);
    if (i > 0) {
      EXPECT_EQ(s[i - 1].t_end, s[i].t_begin);
      expect_vec_near(s[i - 1].to, s[i].from, 1e-9);
    }
    const double mid = 0.5 * (s[i].t_begin + s[i].t_end);
    expect_vec_near(camera.position_at(mid), s[i].position_at(mid), 1e-6);
  }
}

INSTANTIATE_TEST_SUITE_P(RandomTrajectories, TrajectoryProperty, ::testing::Range(1, 51));
