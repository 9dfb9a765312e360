#include "core/scenario/value_range.hpp"

#include <gtest/gtest.h>

#include <cmath>

using covernet::core::format_number;
using covernet::core::ValueRange;

TEST(ValueRange, OpenAndClosedEnds) {
  const auto positive = ValueRange::positive();
  EXPECT_FALSE(positive.contains(0.0));
  EXPECT_TRUE(positive.contains(1e-300));
  EXPECT_EQ(positive.describe(), "(0, inf)");

  const auto unit = ValueRange::unit();
  EXPECT_TRUE(unit.contains(0.0));
  EXPECT_TRUE(unit.contains(1.0));
  EXPECT_FALSE(unit.contains(1.0000001));
  EXPECT_EQ(unit.describe(), "[0, 1]");

  EXPECT_EQ(ValueRange::open(-1.5, 2).describe(), "(-1.5, 2)");
  EXPECT_EQ(ValueRange::at_least(3).describe(), "[3, inf)");
  EXPECT_EQ(ValueRange::any().describe(), "(-inf, inf)");
}

TEST(ValueRange, NanIsNeverInside) {
  EXPECT_FALSE(ValueRange::any().contains(std::nan("")));
  EXPECT_FALSE(ValueRange::unit().contains(std::nan("")));
}

TEST(ValueRange, FormatNumberIsShortestRoundTrip) {
  EXPECT_EQ(format_number(-3.0), "-3");
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(1e-9), "1e-09");
  EXPECT_EQ(format_number(ValueRange::kInf), "inf");
  EXPECT_EQ(format_number(-ValueRange::kInf), "-inf");
}
