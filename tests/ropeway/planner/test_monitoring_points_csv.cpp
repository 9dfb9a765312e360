// Monitoring points CSV: header optional, z optional, bad rows named by line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ropeway/planner/monitoring_points_csv.hpp"

using covernet::core::parse_monitoring_points;
using covernet::core::PointsCsvError;
using covernet::core::Vec3;
using ::testing::HasSubstr;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_monitoring_points(text, "p.csv");
  } catch (const PointsCsvError& e) {
    return e.what();
  }
  return "";
}

TEST(MonitoringPointsCsv, ReadsRowsWithAndWithoutHeader) {
  const auto with = parse_monitoring_points("x,y,z\n1,2,3\n4.5, 5 ,6\n", "p.csv");
  ASSERT_EQ(with.size(), 2u);
  EXPECT_EQ(with[1], (Vec3{4.5, 5, 6}));
  const auto without = parse_monitoring_points("1,2,3\n\n# comment\n4,5,6\n", "p.csv");
  const std::vector<Vec3> expected{{1, 2, 3}, {4, 5, 6}};
  EXPECT_EQ(without, expected);
}

TEST(MonitoringPointsCsv, TwoColumnsMeanZZero) {
  const auto p = parse_monitoring_points("x,y\n1,2\n3,4\n", "p.csv");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[1], (Vec3{3, 4, 0}));
}

TEST(MonitoringPointsCsv, BadRowsNameTheirLine) {
  EXPECT_THAT(error_of("x,y,z\n1,2,3\n1,abc,3\n"), HasSubstr("p.csv line 3"));
  EXPECT_THAT(error_of("x,y,z\n1,2,3\n1,abc,3\n"), HasSubstr("'abc' is not a finite number (column y)"));
  EXPECT_THAT(error_of("1,2,3\n1\n"), HasSubstr("line 2: expected x,y or x,y,z"));
  EXPECT_THAT(error_of("1,2,3\n1,2\n"), HasSubstr("line 2: expected 3 fields"));
  EXPECT_THAT(error_of("1,2,3,4\n"), HasSubstr("line 1"));
  EXPECT_THAT(error_of("1,2,nan\n"), HasSubstr("line 1"));
  EXPECT_THAT(error_of("1,2,\n"), HasSubstr("line 1"));
  EXPECT_THAT(error_of("x,y,z\n"), HasSubstr("no monitoring points"));
}

TEST(MonitoringPointsCsv, WrittenCsvReadsBackToTheSamePoints) {
  const std::vector<Vec3> points{{0.001, 2.5, 10.5}, {-3, 4.25, 0}};
  EXPECT_EQ(parse_monitoring_points(covernet::core::monitoring_points_csv(points), "w"), points);
}

}  // namespace
