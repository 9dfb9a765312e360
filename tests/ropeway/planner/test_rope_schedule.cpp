// A rope camera's schedule: patrol legs end to end, dwell hovers, replanning.
#include "ropeway/planner/rope_schedule.hpp"

#include <gtest/gtest.h>

using namespace covernet::core;

TEST(RopeSchedule, PatrolGoesEndToEndAndBack) {
  const RopeSchedule s({Vec3{0, 0, 0}, Vec3{6, 8, 0}}, 2.0, {0.0, 0.0});
  RopeLeg leg = s.first();
  EXPECT_FALSE(leg.hover);
  EXPECT_EQ(leg.motion, (MotionSegment{0.0, 5.0, {0, 0, 0}, {6, 8, 0}}));
  leg = s.after(leg);
  EXPECT_EQ(leg.motion, (MotionSegment{5.0, 10.0, {6, 8, 0}, {0, 0, 0}}));
  EXPECT_EQ(leg.end, 0u);
}

TEST(RopeSchedule, DwellHoversOnArrival) {
  const RopeSchedule s({Vec3{0, 0, 0}, Vec3{10, 0, 0}}, 1.0, {3.0, 0.0});
  RopeLeg leg = s.first();
  EXPECT_TRUE(leg.hover);
  EXPECT_EQ(leg.motion, (MotionSegment{0.0, 3.0, {0, 0, 0}, {0, 0, 0}}));
  leg = s.after(leg);  // to end 1, no hover there
  EXPECT_EQ(leg.motion.t_end, 13.0);
  leg = s.after(leg);
  EXPECT_FALSE(leg.hover);
  EXPECT_EQ(leg.motion, (MotionSegment{13.0, 23.0, {10, 0, 0}, {0, 0, 0}}));
  leg = s.after(leg);
  EXPECT_TRUE(leg.hover);
  EXPECT_EQ(leg.motion.t_end, 26.0);
}

TEST(RopeSchedule, ContinuedKeepsATravelAndStretchesAHover) {
  RopeSchedule s({Vec3{0, 0, 0}, Vec3{10, 0, 0}}, 1.0, {2.0, 0.0});
  const RopeLeg travel{MotionSegment{2.0, 12.0, {0, 0, 0}, {10, 0, 0}}, false, 1};
  const RopeLeg rest = s.continued(travel, 5.0);
  EXPECT_EQ(rest.motion, (MotionSegment{5.0, 12.0, {3, 0, 0}, {10, 0, 0}}));
  const RopeLeg hover{MotionSegment{22.0, 24.0, {0, 0, 0}, {0, 0, 0}}, true, 0};
  s.set_dwell(0, 10.0);
  EXPECT_EQ(s.continued(hover, 23.0).motion, (MotionSegment{23.0, 32.0, {0, 0, 0}, {0, 0, 0}}));
  EXPECT_THROW(RopeSchedule({Vec3{1, 1, 1}, Vec3{1, 1, 1}}, 1.0, {0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(RopeSchedule({Vec3{0, 0, 0}, Vec3{1, 1, 1}}, 0.0, {0.0, 0.0}), std::invalid_argument);
}
