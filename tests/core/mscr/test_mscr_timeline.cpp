// The MSCR timeline: its CSV form (what sim and run both write) and the
// threshold times summaries report.
#include "core/mscr/mscr_timeline.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

using namespace covernet::core;
using ::testing::HasSubstr;

namespace {

MscrTimeline sample() {
  MscrTimeline t(3);
  t.append({0.5, (0.25 + 1.0 / 16 + 1.0 / 64) / 3, {0.25, 1.0 / 16, 1.0 / 64}, 1});
  t.append({12.25, 0.1234567891234, {1.0 / 3, 2.0 / 3, 0.999999999}, 17});
  t.append({40000.0, 1.0, {1.0, 1.0, 1.0}, 18446744073709551615ull});
  return t;
}

std::string error_of(const std::string& csv) {
  try {
    MscrTimeline::from_csv(csv);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an error for:\n" << csv;
  return "";
}

const std::string kHeader = "t,mscr,r1,r2,delivered\n";

}  // namespace

TEST(MscrTimeline, CsvFormat) {
  const MscrTimeline t = sample();
  EXPECT_EQ(t.csv_header(), "t,mscr,r1,r2,r3,delivered\n");
  EXPECT_EQ(MscrTimeline::csv_row(t.rows()[0]), "0.500,0.109375000,0.250000000,0.062500000,0.015625000,1\n");
  EXPECT_EQ(t.to_csv().substr(0, t.csv_header().size()), t.csv_header());
  EXPECT_EQ(MscrTimeline(2).to_csv(), kHeader);
}

TEST(MscrTimeline, CsvRoundTripIsExact) {
  const std::string csv = sample().to_csv();
  const MscrTimeline back = MscrTimeline::from_csv(csv);
  EXPECT_EQ(back.depth(), 3);
  ASSERT_EQ(back.rows().size(), 3u);
  EXPECT_EQ(back.to_csv(), csv);
  EXPECT_EQ(MscrTimeline::from_csv(back.to_csv()).to_csv(), csv);
  EXPECT_DOUBLE_EQ(back.rows()[1].t, 12.25);
  EXPECT_NEAR(back.rows()[1].mscr, 0.123456789, 1e-12);  // 9 decimals kept
  EXPECT_EQ(back.rows()[1].delivered, 17u);
  EXPECT_EQ(back.rows()[2].delivered, 18446744073709551615ull);
  EXPECT_EQ(back.rows()[0].ratios, (std::vector<double>{0.25, 0.0625, 0.015625}));
  // A header-only file keeps its depth.
  const MscrTimeline empty = MscrTimeline::from_csv(MscrTimeline(7).to_csv());
  EXPECT_EQ(empty.depth(), 7);
  EXPECT_TRUE(empty.rows().empty());
}

TEST(MscrTimeline, ReadsCrlfAndBlankLines) {
  const MscrTimeline t =
      MscrTimeline::from_csv("t,mscr,r1,r2,delivered\r\n1.000,0.5,0.5,0.5,3\r\n\n2.0,1,1,1,4\n");
  ASSERT_EQ(t.rows().size(), 2u);
  EXPECT_EQ(t.rows()[0].delivered, 3u);
  EXPECT_DOUBLE_EQ(t.rows()[1].t, 2.0);
}

TEST(MscrTimeline, FirstTimeAtLeast) {
  MscrTimeline t(1);
  EXPECT_EQ(t.first_time_at_least(0.0), std::nullopt);
  t.append({1.0, 0.1, {0.1}, 1});
  t.append({2.0, 0.5, {0.5}, 2});
  t.append({3.0, 1.0 - 5e-10, {1.0}, 3});  // "every block", within 1e-9
  t.append({4.0, 1.0, {1.0}, 4});
  EXPECT_EQ(t.first_time_at_least(0.0), 1.0);
  EXPECT_EQ(t.first_time_at_least(0.1), 1.0);
  EXPECT_EQ(t.first_time_at_least(0.3), 2.0);
  EXPECT_EQ(t.first_time_at_least(0.5), 2.0);
  EXPECT_EQ(t.first_time_at_least(0.85), 3.0);
  EXPECT_EQ(t.first_time_at_least(1.0), 3.0);
  EXPECT_EQ(t.first_time_at_least(1.01), std::nullopt);
  MscrTimeline short_of_one(1);
  short_of_one.append({9.0, 1.0 - 1e-6, {1.0}, 1});
  EXPECT_EQ(short_of_one.first_time_at_least(1.0), std::nullopt);
}

TEST(MscrTimeline, MalformedCsvNamesTheLine) {
  EXPECT_THAT(error_of(""), HasSubstr("empty"));
  EXPECT_THAT(error_of("time,value\n"), HasSubstr("line 1"));
  EXPECT_THAT(error_of("t,mscr,delivered\n"), HasSubstr("line 1"));  // no levels
  EXPECT_THAT(error_of(kHeader + "1.0,0.5,0.5,0.5,1\n2.0,0.5,0.5,1\n"), HasSubstr("line 3"));
  EXPECT_THAT(error_of(kHeader + "1.0,0.5,0.5,0.5,1\n2.0,0.5,0.5,0.5,1,9\n"), HasSubstr("line 3"));
  EXPECT_THAT(error_of(kHeader + "abc,0.5,0.5,0.5,1\n"), HasSubstr("line 2: not a number"));
  EXPECT_THAT(error_of(kHeader + "1.0,0.5,,0.5,1\n"), HasSubstr("line 2"));
  // Blank lines are skipped but still counted.
  EXPECT_THAT(error_of(kHeader + "\n\n1.0,0.5,0.5,x,1\n"), HasSubstr("line 4"));
}

TEST(MscrTimeline, TrailingGarbageAndNegativeCountsAreMalformed) {
  EXPECT_THAT(error_of(kHeader + "1.0x,0.5,0.5,0.5,1\n"), HasSubstr("line 2"));
  EXPECT_THAT(error_of(kHeader + "1.0,0.5,0.5,0.5,1\n1.5,0.5,0.5abc,0.5,2\n"), HasSubstr("line 3"));
  EXPECT_THAT(error_of(kHeader + "1.0,0.5,0.5,0.5,-1\n"), HasSubstr("line 2"));
  EXPECT_THAT(error_of(kHeader + "1.0,0.5,0.5,0.5,1.5\n"), HasSubstr("line 2"));
  EXPECT_THAT(error_of(kHeader + "1.0,0.5,0.5,0.5,99999999999999999999999\n"), HasSubstr("line 2"));
}
