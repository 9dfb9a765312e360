// The shipped maps: 98 points in the paper's field with the documented
// spacing, and deploy/maps/*.csv equal to the generator's output.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "ropeway/planner/monitoring_points_csv.hpp"
#include "ropeway/planner/ropeway_maps.hpp"

using namespace covernet::core;

namespace {

double nearest_other(const std::vector<Vec3>& p, std::size_t i) {
  double best = 1e300;
  for (std::size_t j = 0; j < p.size(); ++j) {
    if (j != i) best = std::min(best, distance(p[i], p[j]));
  }
  return best;
}

void expect_in_field(const std::vector<Vec3>& p) {
  ASSERT_EQ(p.size(), 98u);
  for (const Vec3& v : p) {
    EXPECT_GE(v.x, 0.0);
    EXPECT_LE(v.x, 40.0);
    EXPECT_GE(v.y, 0.0);
    EXPECT_LE(v.y, 32.0);
    EXPECT_GE(v.z, 0.0);
    EXPECT_LE(v.z, 10.5);
  }
}

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RopewayMaps, GridIsAbout4mApart) {
  const auto p = ropeway_grid_map();
  expect_in_field(p);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GE(nearest_other(p, i), 4.0 - 1e-9);
    EXPECT_LE(nearest_other(p, i), 4.3);
  }
}

TEST(RopewayMaps, TrailIsDenseAlongTheTrailAndSparseElsewhere) {
  const auto p = ropeway_trail_map();
  expect_in_field(p);
  for (std::size_t i = 0; i < 46; ++i) {
    EXPECT_GE(nearest_other(p, i), 1.5) << i;
    EXPECT_LE(nearest_other(p, i), 2.5) << i;
  }
  for (std::size_t i = 46; i < p.size(); ++i) {
    EXPECT_GE(nearest_other(p, i), 2.0) << i;
    EXPECT_LE(nearest_other(p, i), 5.5) << i;
  }
}

TEST(RopewayMaps, CommittedCsvsAreTheGeneratorsOutput) {
  const std::string dir = std::string(COVERNET_SOURCE_DIR) + "/deploy/maps/";
  EXPECT_EQ(file_text(dir + "map1-grid.csv"), monitoring_points_csv(ropeway_grid_map()));
  EXPECT_EQ(file_text(dir + "map2-trail.csv"), monitoring_points_csv(ropeway_trail_map()));
  EXPECT_EQ(read_monitoring_points(dir + "map2-trail.csv"), ropeway_trail_map());
}

}  // namespace
