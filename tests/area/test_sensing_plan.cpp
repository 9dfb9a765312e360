#include "area/sensing_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

using covernet::core::bfs_points;
using covernet::core::eddy_sweep_points;
using covernet::core::parse_sensing_policy;
using covernet::core::sensing_points;
using covernet::core::SensingPolicy;
using covernet::core::Vec3;
using covernet::core::xy_sweep_points;

namespace {

using Cell = std::pair<int, int>;  // (col, row)

// Block centres of an m x m grid with block size b and origin (0, 0), in the
// given (col, row) order. Plans are exact here: b and every centre are dyadic.
std::vector<Vec3> centres(double b, const std::vector<Cell>& cells) {
  std::vector<Vec3> out;
  for (auto [c, r] : cells) out.push_back({(c + 0.5) * b, (r + 0.5) * b, 0.0});
  return out;
}

// Which block each point's centre is, checking it is exactly on a centre.
std::vector<Cell> cells_of(const std::vector<Vec3>& points, Vec3 origin, double b) {
  std::vector<Cell> out;
  for (const Vec3& p : points) {
    const double cx = (p.x - origin.x) / b - 0.5;
    const double cy = (p.y - origin.y) / b - 0.5;
    EXPECT_EQ(cx, std::round(cx)) << "x " << p.x << " is not a block centre";
    EXPECT_EQ(cy, std::round(cy)) << "y " << p.y << " is not a block centre";
    out.emplace_back(static_cast<int>(std::lround(cx)), static_cast<int>(std::lround(cy)));
  }
  return out;
}

void expect_every_block_once(const std::vector<Cell>& cells, int m) {
  ASSERT_EQ(cells.size(), static_cast<std::size_t>(m * m));
  std::set<Cell> seen(cells.begin(), cells.end());
  EXPECT_EQ(seen.size(), cells.size()) << "a block is visited twice";
  for (auto [c, r] : seen) {
    EXPECT_TRUE(c >= 0 && c < m && r >= 0 && r < m) << c << "," << r;
  }
}

void expect_consecutive_adjacent(const std::vector<Vec3>& points, double b) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    EXPECT_NEAR(covernet::core::distance(points[i - 1], points[i]), b, 1e-9 * b) << "step " << i;
  }
}

constexpr Vec3 kOrigin{0.0, 0.0, 0.0};

}  // namespace

TEST(SensingPlan, PolicyNamesRoundTrip) {
  for (SensingPolicy p : {SensingPolicy::xy_sweep, SensingPolicy::eddy_sweep, SensingPolicy::bfs}) {
    EXPECT_EQ(parse_sensing_policy(to_string(p)), p);
  }
  EXPECT_EQ(to_string(SensingPolicy::eddy_sweep), "eddy_sweep");
  EXPECT_EQ(parse_sensing_policy("xy_sweep"), SensingPolicy::xy_sweep);
  EXPECT_THROW(parse_sensing_policy("BFS"), std::invalid_argument);
  EXPECT_THROW(parse_sensing_policy("eddy"), std::invalid_argument);
  EXPECT_THROW(parse_sensing_policy(""), std::invalid_argument);
}

TEST(SensingPlan, PaperScenarioCounts) {
  EXPECT_EQ(sensing_points(SensingPolicy::xy_sweep, kOrigin, 512.0, 16).size(), 256u);
  EXPECT_EQ(sensing_points(SensingPolicy::eddy_sweep, kOrigin, 512.0, 16).size(), 256u);
  EXPECT_EQ(sensing_points(SensingPolicy::bfs, kOrigin, 512.0, 16).size(), 341u);
}

TEST(SensingPlan, DispatchMatchesPolicyFunctions) {
  const Vec3 o{512.0, 0.0, 0.0};
  EXPECT_EQ(sensing_points(SensingPolicy::xy_sweep, o, 512.0, 16), xy_sweep_points(o, 512.0, 16));
  EXPECT_EQ(sensing_points(SensingPolicy::eddy_sweep, o, 512.0, 16), eddy_sweep_points(o, 512.0, 16));
  EXPECT_EQ(sensing_points(SensingPolicy::bfs, o, 512.0, 16), bfs_points(o, 512.0, 16));
}

TEST(SensingPlan, XySweepSmallGridsByHand) {
  EXPECT_EQ(xy_sweep_points(kOrigin, 8.0, 1), centres(8.0, {{0, 0}}));
  EXPECT_EQ(xy_sweep_points(kOrigin, 8.0, 2), centres(4.0, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  EXPECT_EQ(xy_sweep_points(kOrigin, 8.0, 4), centres(2.0, {{0, 0},
                                                            {1, 0},
                                                            {2, 0},
                                                            {3, 0},
                                                            {3, 1},
                                                            {2, 1},
                                                            {1, 1},
                                                            {0, 1},
                                                            {0, 2},
                                                            {1, 2},
                                                            {2, 2},
                                                            {3, 2},
                                                            {3, 3},
                                                            {2, 3},
                                                            {1, 3},
                                                            {0, 3}}));
  EXPECT_EQ(xy_sweep_points(kOrigin, 9.0, 3),
            centres(3.0, {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 1}, {0, 2}, {1, 2}, {2, 2}}));
}

TEST(SensingPlan, EddySweepSmallGridsByHand) {
  EXPECT_EQ(eddy_sweep_points(kOrigin, 8.0, 1), centres(8.0, {{0, 0}}));
  EXPECT_EQ(eddy_sweep_points(kOrigin, 8.0, 2), centres(4.0, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  EXPECT_EQ(eddy_sweep_points(kOrigin, 9.0, 3),
            centres(3.0, {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}, {1, 1}}));
  EXPECT_EQ(eddy_sweep_points(kOrigin, 8.0, 4), centres(2.0, {{0, 0},
                                                              {1, 0},
                                                              {2, 0},
                                                              {3, 0},
                                                              {3, 1},
                                                              {3, 2},
                                                              {3, 3},
                                                              {2, 3},
                                                              {1, 3},
                                                              {0, 3},
                                                              {0, 2},
                                                              {0, 1},
                                                              {1, 1},
                                                              {2, 1},
                                                              {2, 2},
                                                              {1, 2}}));
  EXPECT_EQ(eddy_sweep_points(kOrigin, 10.0, 5),
            centres(2.0, {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {4, 1}, {4, 2}, {4, 3}, {4, 4},
                          {3, 4}, {2, 4}, {1, 4}, {0, 4}, {0, 3}, {0, 2}, {0, 1}, {1, 1}, {2, 1},
                          {3, 1}, {3, 2}, {3, 3}, {2, 3}, {1, 3}, {1, 2}, {2, 2}}));
}

TEST(SensingPlan, SweepsVisitEveryBlockOnceThroughAdjacentBlocks) {
  for (int m : {1, 2, 3, 4, 5, 6, 7, 16, 33}) {
    SCOPED_TRACE(m);
    const double side = 512.0;
    const double b = side / m;
    const Vec3 o{100.0, -50.0, 0.0};
    for (SensingPolicy p : {SensingPolicy::xy_sweep, SensingPolicy::eddy_sweep}) {
      SCOPED_TRACE(to_string(p));
      const auto points = sensing_points(p, o, side, m);
      // Non-dyadic b: compare against centres with a tolerance instead.
      std::vector<Cell> cells;
      for (const Vec3& pt : points) {
        const double cx = (pt.x - o.x) / b - 0.5;
        const double cy = (pt.y - o.y) / b - 0.5;
        EXPECT_NEAR(cx, std::round(cx), 1e-9);
        EXPECT_NEAR(cy, std::round(cy), 1e-9);
        EXPECT_EQ(pt.z, 0.0);
        cells.emplace_back(static_cast<int>(std::lround(cx)), static_cast<int>(std::lround(cy)));
      }
      expect_every_block_once(cells, m);
      expect_consecutive_adjacent(points, b);
      EXPECT_EQ(cells.front(), (Cell{0, 0})) << "starts at the origin block";
    }
  }
}

TEST(SensingPlan, BfsFirstDepthsByHand) {
  // W = 512, m = 16: depth 1 is the centre, depth 2 the quadrant centres in
  // the order (dx,dy), (dx+W/2,dy), (dx+W/2,dy+H/2), (dx,dy+H/2).
  const auto points = bfs_points(kOrigin, 512.0, 16);
  ASSERT_EQ(points.size(), 341u);
  EXPECT_EQ(points[0], (Vec3{256, 256, 0}));
  EXPECT_EQ(points[1], (Vec3{128, 128, 0}));
  EXPECT_EQ(points[2], (Vec3{384, 128, 0}));
  EXPECT_EQ(points[3], (Vec3{384, 384, 0}));
  EXPECT_EQ(points[4], (Vec3{128, 384, 0}));
  // Depth 3 recurses the quadrants in the same order: first the lower-left
  // quadrant's four children, then the lower-right's.
  const std::vector<Vec3> depth3_head = {{64, 64, 0},   {192, 64, 0},  {192, 192, 0},
                                         {64, 192, 0},  {320, 64, 0},  {448, 64, 0},
                                         {448, 192, 0}, {320, 192, 0}, {320, 320, 0}};
  for (std::size_t i = 0; i < depth3_head.size(); ++i) EXPECT_EQ(points[5 + i], depth3_head[i]) << i;
}

TEST(SensingPlan, BfsSmallGridsByHand) {
  EXPECT_EQ(bfs_points(kOrigin, 8.0, 1), (std::vector<Vec3>{{4, 4, 0}}));
  EXPECT_EQ(bfs_points(kOrigin, 8.0, 2),
            (std::vector<Vec3>{{4, 4, 0}, {2, 2, 0}, {6, 2, 0}, {6, 6, 0}, {2, 6, 0}}));
  const std::vector<Vec3> m4 = {
      {4, 4, 0},                                   // depth 1
      {2, 2, 0}, {6, 2, 0}, {6, 6, 0}, {2, 6, 0},  // depth 2
      {1, 1, 0}, {3, 1, 0}, {3, 3, 0}, {1, 3, 0},  // depth 3, quadrant (0,0)
      {5, 1, 0}, {7, 1, 0}, {7, 3, 0}, {5, 3, 0},  //          quadrant (W/2,0)
      {5, 5, 0}, {7, 5, 0}, {7, 7, 0}, {5, 7, 0},  //          quadrant (W/2,H/2)
      {1, 5, 0}, {3, 5, 0}, {3, 7, 0}, {1, 7, 0},  //          quadrant (0,H/2)
  };
  EXPECT_EQ(bfs_points(kOrigin, 8.0, 4), m4);
}

TEST(SensingPlan, BfsDepthSizesAndLastDepthIsEveryBlockCentreOnce) {
  const double side = 512.0;
  const int m = 16;
  const double b = side / m;
  const auto points = bfs_points(kOrigin, side, m);
  // Depth d (1-based) occupies [(4^(d-1) - 1)/3, (4^d - 1)/3).
  std::size_t begin = 0;
  for (int d = 1; d <= 5; ++d) {
    const std::size_t count = std::size_t{1} << (2 * (d - 1));
    const double square = side / static_cast<double>(1 << (d - 1));
    std::set<std::pair<double, double>> seen;
    for (std::size_t i = begin; i < begin + count; ++i) {
      // Centres of squares of side W/2^(d-1): an odd multiple of half a square.
      const double hx = points[i].x / (square / 2);
      const double hy = points[i].y / (square / 2);
      EXPECT_EQ(std::fmod(hx, 2.0), 1.0) << "depth " << d << " point " << i;
      EXPECT_EQ(std::fmod(hy, 2.0), 1.0) << "depth " << d << " point " << i;
      seen.insert({points[i].x, points[i].y});
    }
    EXPECT_EQ(seen.size(), count) << "depth " << d;
    begin += count;
  }
  ASSERT_EQ(begin, points.size());
  const std::vector<Vec3> last(points.end() - 256, points.end());
  expect_every_block_once(cells_of(last, kOrigin, b), m);
}

TEST(SensingPlan, BfsEarlierDepthsAreNotBlockCentres) {
  const auto points = bfs_points(kOrigin, 512.0, 16);
  for (std::size_t i = 0; i < 85; ++i) {
    // Block corners: whole multiples of the 32 m block size.
    EXPECT_EQ(std::fmod(points[i].x, 32.0), 0.0) << i;
    EXPECT_EQ(std::fmod(points[i].y, 32.0), 0.0) << i;
  }
}

TEST(SensingPlan, BfsLastDepthMatchesSweepCentresBitForBit) {
  // Non-dyadic side: all policies must still agree exactly on block centres.
  const Vec3 o{0.1, 1000.3, 0.0};
  const double side = 100.7;
  const auto bfs = bfs_points(o, side, 8);
  const auto xy = xy_sweep_points(o, side, 8);
  std::set<std::pair<double, double>> last, sweep;
  for (std::size_t i = bfs.size() - 64; i < bfs.size(); ++i) last.insert({bfs[i].x, bfs[i].y});
  for (const Vec3& p : xy) sweep.insert({p.x, p.y});
  EXPECT_EQ(last, sweep);
}

TEST(SensingPlan, ShiftingTheOriginShiftsEveryPoint) {
  const Vec3 shift{512.0, 512.0, 0.0};
  for (SensingPolicy p : {SensingPolicy::xy_sweep, SensingPolicy::eddy_sweep, SensingPolicy::bfs}) {
    SCOPED_TRACE(to_string(p));
    const auto base = sensing_points(p, kOrigin, 512.0, 16);
    const auto moved = sensing_points(p, shift, 512.0, 16);
    ASSERT_EQ(base.size(), moved.size());
    for (std::size_t i = 0; i < base.size(); ++i) EXPECT_EQ(moved[i], base[i] + shift) << i;
  }
}

TEST(SensingPlan, RejectsBadArguments) {
  for (SensingPolicy p : {SensingPolicy::xy_sweep, SensingPolicy::eddy_sweep, SensingPolicy::bfs}) {
    EXPECT_THROW(sensing_points(p, kOrigin, 0.0, 4), std::invalid_argument);
    EXPECT_THROW(sensing_points(p, kOrigin, -1.0, 4), std::invalid_argument);
    EXPECT_THROW(sensing_points(p, kOrigin, NAN, 4), std::invalid_argument);
    EXPECT_THROW(sensing_points(p, kOrigin, INFINITY, 4), std::invalid_argument);
    EXPECT_THROW(sensing_points(p, kOrigin, 512.0, 0), std::invalid_argument);
    EXPECT_THROW(sensing_points(p, kOrigin, 512.0, -4), std::invalid_argument);
    EXPECT_THROW(sensing_points(p, kOrigin, 512.0, covernet::core::kMaxPlanBlocksPerEdge * 2),
                 std::invalid_argument);
    EXPECT_THROW(sensing_points(p, Vec3{NAN, 0, 0}, 512.0, 4), std::invalid_argument);
  }
  EXPECT_THROW(bfs_points(kOrigin, 512.0, 3), std::invalid_argument);
  EXPECT_THROW(bfs_points(kOrigin, 512.0, 12), std::invalid_argument);
  EXPECT_NO_THROW(xy_sweep_points(kOrigin, 512.0, 12));
}
