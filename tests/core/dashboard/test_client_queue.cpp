// ClientQueue: bounded, never blocks the producer, drops a slow client's
// backlog and asks for a snapshot instead.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "core/dashboard/client_queue.hpp"

using covernet::core::ClientQueue;
using namespace std::chrono_literals;

TEST(ClientQueue, DeliversFramesInOrder) {
  ClientQueue q(8);
  EXPECT_TRUE(q.push("a"));
  EXPECT_TRUE(q.push("b"));
  const auto batch = q.take(0ms);
  EXPECT_FALSE(batch.needs_snapshot);
  EXPECT_EQ(batch.frames, (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(q.take(0ms).frames.empty());
}

TEST(ClientQueue, OverflowDropsTheBacklogAndAsksForASnapshot) {
  ClientQueue q(3);
  for (const char* f : {"1", "2", "3"}) EXPECT_TRUE(q.push(f));
  EXPECT_FALSE(q.push("4"));  // full: backlog dropped
  EXPECT_FALSE(q.push("5"));  // covered by the coming snapshot
  auto batch = q.take(0ms);
  EXPECT_TRUE(batch.needs_snapshot);
  EXPECT_TRUE(batch.frames.empty());
  EXPECT_EQ(q.dropped(), 1u);
  // After the snapshot the client is streamed again.
  EXPECT_TRUE(q.push("6"));
  batch = q.take(0ms);
  EXPECT_FALSE(batch.needs_snapshot);
  EXPECT_EQ(batch.frames, (std::vector<std::string>{"6"}));
}

TEST(ClientQueue, TakeWaitsForAPushFromAnotherThread) {
  ClientQueue q(4);
  std::thread producer([&] {
    std::this_thread::sleep_for(20ms);
    q.push("late");
  });
  const auto batch = q.take(5s);
  producer.join();
  EXPECT_EQ(batch.frames, (std::vector<std::string>{"late"}));
}

TEST(ClientQueue, CloseWakesAWaitingTake) {
  ClientQueue q(4);
  std::thread closer([&] {
    std::this_thread::sleep_for(20ms);
    q.close();
  });
  const auto batch = q.take(5s);
  closer.join();
  EXPECT_TRUE(q.closed());
  EXPECT_TRUE(batch.frames.empty());
}

TEST(ClientQueue, ZeroCapacityIsRejected) { EXPECT_THROW(ClientQueue(0), std::invalid_argument); }
