// The independent checker finds each kind of broken constraint in a hand-made plan.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ropeway/planner/plan_checker.hpp"

using namespace covernet::core;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

namespace {

// Two monitoring points, each its own merged point, on a chain
// empty - A - B - empty: legal for l_max = 10, q·r_d = 2.5.
struct Fixture {
  std::vector<Vec3> points{{0, 0, 0}, {4, 0, 0}};
  RopeParameters params{10.0, 10.0, 1.5707963267948966, 0.25};
  RopePlan plan{{{{0, 0, 0}, {0}}, {{4, 0, 0}, {1}}, {{-5, 0, 0}, {}}, {{9, 0, 0}, {}}},
                {{2, 0}, {0, 1}, {1, 3}}};
};

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

TEST(PlanChecker, AcceptsALegalPlan) {
  Fixture f;
  EXPECT_THAT(check_plan(f.points, f.params, f.plan), IsEmpty());
}

TEST(PlanChecker, FindsARopeOverTheLimit) {
  Fixture f;
  f.plan.merged_points[3].position = {14.5, 0, 0};
  EXPECT_THAT(joined(check_plan(f.points, f.params, f.plan)),
              HasSubstr("rope 2 is 10.5 m long, over l_max = 10"));
}

TEST(PlanChecker, FindsAMemberTooFarFromItsMergedPoint) {
  Fixture f;
  f.plan.merged_points[0].position = {-3, 0, 0};
  EXPECT_THAT(joined(check_plan(f.points, f.params, f.plan)),
              HasSubstr("monitoring point 0 is 3 m from its merged point 0"));
}

TEST(PlanChecker, FindsPointsInNoneOrTwoMergedPoints) {
  Fixture f;
  f.plan.merged_points[0].members.clear();
  f.plan.merged_points[1].members = {0, 1};
  f.plan.merged_points[3].members = {1};
  const auto text = joined(check_plan(f.points, f.params, f.plan));
  EXPECT_THAT(text, HasSubstr("monitoring point 1 belongs to 2 merged points"));
  f.plan.merged_points[1].members = {0};
  f.plan.merged_points[3].members = {};
  EXPECT_THAT(joined(check_plan(f.points, f.params, f.plan)),
              HasSubstr("monitoring point 1 belongs to 0 merged points"));
}

TEST(PlanChecker, FindsTooFewRopesAndNoPairing) {
  Fixture f;
  f.plan.ropes = {{0, 1}};  // two non-empty merged points share one rope
  const auto text = joined(check_plan(f.points, f.params, f.plan));
  EXPECT_THAT(text, HasSubstr("merged point 0 has 1 ropes, needs >= 2"));
  EXPECT_THAT(text, HasSubstr("only 1 of 2 non-empty merged points can be paired"));
}

TEST(PlanChecker, FindsMalformedRopes) {
  Fixture f;
  f.plan.ropes.push_back({1, 1});
  f.plan.ropes.push_back({0, 7});
  const auto text = joined(check_plan(f.points, f.params, f.plan));
  EXPECT_THAT(text, HasSubstr("rope 3 must join two distinct merged points"));
  EXPECT_THAT(text, HasSubstr("rope 4 must join two distinct merged points"));
}

}  // namespace
