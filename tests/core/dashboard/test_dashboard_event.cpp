// Dashboard events as JSON lines: round trip, and bad lines rejected with a reason.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/dashboard/dashboard_event.hpp"

using covernet::core::DashboardEvent;
using covernet::core::event_from_json_line;
using covernet::core::to_json_line;
using ::testing::HasSubstr;

TEST(DashboardEvent, RoundTripsThroughAJsonLine) {
  DashboardEvent e{7, "link", 12.5, {{"a", "sn0"}, {"b", "gn0"}, {"up", true}}};
  const std::string line = to_json_line(e);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const DashboardEvent back = event_from_json_line(line);
  EXPECT_EQ(back.seq, 7u);
  EXPECT_EQ(back.kind, "link");
  EXPECT_DOUBLE_EQ(back.t, 12.5);
  EXPECT_EQ(back.fields, e.fields);
}

TEST(DashboardEvent, BadLinesSayWhatIsWrong) {
  auto reason = [](const std::string& line) {
    try {
      event_from_json_line(line);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_THAT(reason("{"), HasSubstr("not JSON"));
  EXPECT_THAT(reason("[1]"), HasSubstr("not a JSON object"));
  EXPECT_THAT(reason(R"({"kind":"end","t":1})"), HasSubstr("'seq'"));
  EXPECT_THAT(reason(R"({"seq":1,"t":1})"), HasSubstr("'kind'"));
  EXPECT_THAT(reason(R"({"seq":1,"kind":"end","t":"late"})"), HasSubstr("'t'"));
}

TEST(DashboardEvent, ANumberPastDoubleIsABadLine) {
  // Found by fuzz_event_log (tests/fuzz/corpus/event_log/crash-number-overflow.jsonl):
  // the JSON parser's out_of_range escaped as a raw library exception.
  for (const std::string line :
       {R"({"seq":1,"kind":"end","t":1e400})", R"({"seq":1,"kind":"x","t":1,"n":-1e999})"}) {
    try {
      event_from_json_line(line);
      ADD_FAILURE() << "accepted " << line;
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr("not JSON")) << line;
    }
  }
}
