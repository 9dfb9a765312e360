// DashboardHub: numbers events, logs them, streams them to subscribers after
// a snapshot, and never waits for a client that does not read.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/dashboard/dashboard_hub.hpp"
#include "core/dashboard/event_log.hpp"

using covernet::core::DashboardHub;
using covernet::core::DashboardHubOptions;
using ::testing::HasSubstr;
using namespace std::chrono_literals;

namespace {
std::filesystem::path temp_dir(const std::string& tag) {
  auto d = std::filesystem::temp_directory_path() / ("covernet-hub-" + tag + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(d);
  return d;
}
}  // namespace

TEST(DashboardHub, SubscriberGetsASnapshotThenTheLaterEvents) {
  DashboardHub hub;
  hub.publish("counters", 1, {{"agent", "sn0"}, {"counters", {{"generated", 1}}}});
  hub.flush();
  auto sub = hub.subscribe();
  EXPECT_THAT(sub.snapshot_frame, HasSubstr("event: snapshot\nid: 1\n"));
  EXPECT_THAT(sub.snapshot_frame, HasSubstr("\"generated\":1"));
  hub.publish("mscr", 2, {{"mscr", 0.5}, {"r", {0.5}}, {"delivered", 1}});
  hub.flush();
  const auto batch = sub.queue->take(1s);
  ASSERT_EQ(batch.frames.size(), 1u);
  EXPECT_THAT(batch.frames[0], HasSubstr("id: 2\n"));
  EXPECT_THAT(batch.frames[0], HasSubstr("\"kind\":\"mscr\""));
  EXPECT_EQ(hub.client_count(), 1u);
  hub.unsubscribe(sub.queue);
  EXPECT_EQ(hub.client_count(), 0u);
}

TEST(DashboardHub, AClientThatNeverReadsIsDroppedToASnapshotNotWaitedFor) {
  DashboardHubOptions o;
  o.client_capacity = 4;
  DashboardHub hub(o);
  auto slow = hub.subscribe();
  auto fast = hub.subscribe();
  for (int i = 0; i < 100; ++i) {
    hub.publish("counters", i, {{"agent", "sn0"}, {"counters", {{"generated", i}}}});
    if (i % 3 == 0) {
      hub.flush();
      fast.queue->take(0ms);
    }
  }
  hub.flush();
  EXPECT_TRUE(slow.queue->take(0ms).needs_snapshot);
  EXPECT_THAT(hub.snapshot_frame(), HasSubstr("id: 100\n"));
  EXPECT_THAT(hub.state_json(), HasSubstr("\"generated\":99"));
}

TEST(DashboardHub, WritesEveryEventToTheLogInOrder) {
  const auto dir = temp_dir("log");
  {
    DashboardHubOptions o;
    o.log_path = dir / covernet::core::kDashboardEventLog;
    DashboardHub hub(o);
    hub.publish("mission", 0, {{"mission", {{"kind", "area"}}}});
    hub.publish("end", 3);
  }
  const auto events = covernet::core::read_event_log(dir / covernet::core::kDashboardEventLog);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].seq, 1u);
  EXPECT_EQ(events[0].kind, "mission");
  EXPECT_EQ(events[1].kind, "end");
  EXPECT_DOUBLE_EQ(events[1].t, 3.0);
  std::filesystem::remove_all(dir);
}

TEST(DashboardHub, PublishFromManyThreadsLosesNothing) {
  DashboardHub hub;
  std::vector<std::thread> producers;
  for (int p = 0; p < 4; ++p) {
    producers.emplace_back([&hub, p] {
      for (int i = 0; i < 250; ++i) hub.publish("block", i, {{"col", p}, {"row", i}});
    });
  }
  for (auto& t : producers) t.join();
  hub.flush();
  EXPECT_THAT(hub.state_json(), HasSubstr("\"seq\":1000"));
}

TEST(DashboardEventLog, ATornLastLineIsIgnoredABadLineInTheMiddleIsNamed) {
  const auto dir = temp_dir("torn");
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "events.jsonl") << R"({"seq":1,"kind":"end","t":0})"
                                           "\n"
                                           R"({"seq":2,"ki)";
  }
  EXPECT_EQ(covernet::core::read_event_log(dir / "events.jsonl").size(), 1u);
  {
    std::ofstream(dir / "events.jsonl") << "garbage\n"
                                           R"({"seq":1,"kind":"end","t":0})"
                                           "\n";
  }
  try {
    covernet::core::read_event_log(dir / "events.jsonl");
    ADD_FAILURE() << "accepted a bad line";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("events.jsonl:1: not a dashboard event"));
  }
  EXPECT_THROW(covernet::core::read_event_log(dir / "missing.jsonl"), std::runtime_error);
  std::filesystem::remove_all(dir);
}
