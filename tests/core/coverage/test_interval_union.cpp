#include "core/coverage/interval_union.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

using covernet::core::IntervalUnion;
using covernet::core::TimeInterval;

TEST(IntervalUnion, EmptyHasNoMeasure) {
  IntervalUnion u;
  EXPECT_TRUE(u.empty());
  EXPECT_EQ(u.measure(), 0.0);
  EXPECT_FALSE(u.contains(0.0));
}

TEST(IntervalUnion, EmptyAndReversedIntervalsAreIgnored) {
  IntervalUnion u;
  u.insert(3.0, 3.0);
  u.insert(5.0, 4.0);
  EXPECT_TRUE(u.empty());
}

TEST(IntervalUnion, DisjointInsertionsStaySeparate) {
  IntervalUnion u;
  u.insert(5, 6);
  u.insert(1, 2);
  u.insert(3, 4);
  EXPECT_EQ(u.pieces(), (std::vector<TimeInterval>{{1, 2}, {3, 4}, {5, 6}}));
  EXPECT_DOUBLE_EQ(u.measure(), 3.0);
}

TEST(IntervalUnion, OverlapsMerge) {
  IntervalUnion u;
  u.insert(1, 3);
  u.insert(2, 5);
  EXPECT_EQ(u.pieces(), (std::vector<TimeInterval>{{1, 5}}));
  u.insert(0, 10);  // swallows everything
  EXPECT_EQ(u.pieces(), (std::vector<TimeInterval>{{0, 10}}));
  u.insert(4, 6);  // inside
  EXPECT_EQ(u.piece_count(), 1u);
  EXPECT_DOUBLE_EQ(u.measure(), 10.0);
}

TEST(IntervalUnion, BridgingIntervalJoinsManyPieces) {
  IntervalUnion u;
  for (int i = 0; i < 10; ++i) u.insert(2 * i, 2 * i + 1);
  EXPECT_EQ(u.piece_count(), 10u);
  u.insert(0.5, 17.5);
  EXPECT_EQ(u.pieces(), (std::vector<TimeInterval>{{0, 17.5}, {18, 19}}));
  EXPECT_DOUBLE_EQ(u.measure(), 17.5 + 1.0);
}

// Consecutive segments of one pass give touching intervals; they become one
// piece (the shared instant has measure zero).
TEST(IntervalUnion, TouchingIntervalsMerge) {
  IntervalUnion u;
  u.insert(0, 1);
  u.insert(1, 2);
  u.insert(3, 4);
  u.insert(2, 3);
  EXPECT_EQ(u.pieces(), (std::vector<TimeInterval>{{0, 4}}));
  EXPECT_TRUE(u.contains(1.0));
  EXPECT_FALSE(u.contains(0.0));  // open at the outer ends
  EXPECT_FALSE(u.contains(4.0));
}

TEST(IntervalUnion, MeasureWithinAWindow) {
  IntervalUnion u;
  u.insert(1, 3);
  u.insert(5, 9);
  EXPECT_DOUBLE_EQ(u.measure_within(0, 10), 6.0);
  EXPECT_DOUBLE_EQ(u.measure_within(2, 6), 2.0);
  EXPECT_DOUBLE_EQ(u.measure_within(3, 5), 0.0);
  EXPECT_DOUBLE_EQ(u.measure_within(6, 7), 1.0);
  EXPECT_DOUBLE_EQ(u.measure_within(7, 6), 0.0);
}

TEST(IntervalUnion, InsertUnion) {
  IntervalUnion a;
  a.insert(0, 1);
  IntervalUnion b;
  b.insert(0.5, 2);
  b.insert(4, 5);
  a.insert(b);
  EXPECT_EQ(a.pieces(), (std::vector<TimeInterval>{{0, 2}, {4, 5}}));
  a.clear();
  EXPECT_TRUE(a.empty());
  EXPECT_EQ(a.measure(), 0.0);
}

TEST(IntervalUnion, RejectsNonFiniteBounds) {
  IntervalUnion u;
  EXPECT_THROW(u.insert(0, INFINITY), std::invalid_argument);
  EXPECT_THROW(u.insert(NAN, 1), std::invalid_argument);
}

// Property: for random insertions the union agrees with brute force on a
// fine grid (membership at every sample away from an endpoint, and measure
// within the grid's resolution), and its pieces stay sorted, disjoint and
// non-touching with measure equal to their total length.
class IntervalUnionProperty : public ::testing::TestWithParam<int> {};

TEST_P(IntervalUnionProperty, MatchesFineSampling) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(GetParam()));
  std::uniform_real_distribution<double> start(0.0, 100.0);
  std::exponential_distribution<double> length(0.3);
  std::uniform_int_distribution<int> count(1, 80);

  const int n = count(rng);
  std::vector<TimeInterval> raw;
  IntervalUnion u;
  for (int i = 0; i < n; ++i) {
    const double b = start(rng);
    const double e = b + length(rng);
    raw.push_back({b, e});
    u.insert(b, e);

    // Invariants after every insertion.
    const auto pieces = u.pieces();
    double total = 0.0;
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      EXPECT_LT(pieces[k].begin, pieces[k].end);
      if (k > 0) {
        EXPECT_LT(pieces[k - 1].end, pieces[k].begin);
      }
      total += pieces[k].length();
    }
    EXPECT_NEAR(u.measure(), total, 1e-9);
  }

  const double step = 1e-3;
  const double window_low = 10.0;
  const double window_high = 60.0;
  std::size_t inside = 0;
  std::size_t inside_window = 0;
  const auto samples = static_cast<std::size_t>(130.0 / step);
  for (std::size_t k = 0; k < samples; ++k) {
    const double t = (static_cast<double>(k) + 0.5) * step;
    bool near_endpoint = false;
    bool brute = false;
    for (const auto& r : raw) {
      if (std::abs(t - r.begin) < 1e-9 || std::abs(t - r.end) < 1e-9) near_endpoint = true;
      if (r.begin < t && t < r.end) brute = true;
    }
    if (brute) {
      ++inside;
      if (t > window_low && t < window_high) ++inside_window;
    }
    if (!near_endpoint) {
      ASSERT_EQ(u.contains(t), brute) << "t = " << t;
    }
  }
  // Each endpoint can misplace at most one sample.
  const double tolerance = 2.0 * static_cast<double>(raw.size()) * step + 1e-9;
  EXPECT_NEAR(u.measure(), static_cast<double>(inside) * step, tolerance);
  EXPECT_NEAR(u.measure_within(window_low, window_high), static_cast<double>(inside_window) * step,
              tolerance + 2 * step);
}

INSTANTIATE_TEST_SUITE_P(RandomInputs, IntervalUnionProperty, ::testing::Range(1, 41));

// Property: insertion order does not change the result.
TEST(IntervalUnion, OrderIndependent) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(0.0, 50.0);
  std::vector<TimeInterval> raw(200);
  for (auto& r : raw) {
    r.begin = x(rng);
    r.end = r.begin + x(rng) / 20.0;
  }
  IntervalUnion forward;
  for (const auto& r : raw) forward.insert(r);
  std::shuffle(raw.begin(), raw.end(), rng);
  IntervalUnion shuffled;
  for (const auto& r : raw) shuffled.insert(r);
  EXPECT_EQ(forward.pieces(), shuffled.pieces());
  EXPECT_NEAR(forward.measure(), shuffled.measure(), 1e-9);
}
