// LossAnnouncer: an agent's death becomes AgentLost notices from the clock to
// every live agent, numbered in one sequence, and the scheduler marks it lost
// and wakes the recipients for the current step.
#include "core/lockstep/loss_announcer.hpp"

#include <gtest/gtest.h>

#include <string>
#include <variant>
#include <vector>

#include "core/step/agent.hpp"

using namespace covernet::core;

namespace {

const std::vector<std::string> kAgents = {"cam0", "cam1", "gateway", "ground_station"};

// A scheduler at step 1, past the first step (where everyone runs anyway), in
// which only the ground station has mail and nobody has a due event, so only
// a wake makes the others take part.
LockstepScheduler idle_scheduler() {
  LockstepScheduler s(kAgents.size(), 2000, true);
  for (std::size_t i = 0; i < kAgents.size(); ++i) s.report(i, 1000, false);
  s.deliver(3, 1);
  EXPECT_EQ(s.next_step(), std::optional<std::uint64_t>(1));
  return s;
}

}  // namespace

TEST(LossAnnouncer, TellsEveryLiveAgentFromTheClock) {
  LockstepScheduler s = idle_scheduler();
  LossAnnouncer announcer;
  const std::vector<Envelope> out = announcer.announce(s, kAgents, "cam1", 12.5);
  ASSERT_EQ(out.size(), 3u);
  const std::vector<std::string> to = {out[0].to, out[1].to, out[2].to};
  EXPECT_EQ(to, (std::vector<std::string>{"cam0", "gateway", "ground_station"}));
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out[i].from, kClockSender);
    EXPECT_EQ(out[i].seq, i);
    EXPECT_EQ(out[i].sent_at, 12.5);
    ASSERT_TRUE(std::holds_alternative<AgentLost>(out[i].payload));
    EXPECT_EQ(std::get<AgentLost>(out[i].payload).agent, "cam1");
  }
}

TEST(LossAnnouncer, MarksTheAgentLostAndWakesTheOthersForThisStep) {
  LockstepScheduler s = idle_scheduler();
  for (std::size_t i : {0u, 1u, 2u}) EXPECT_FALSE(s.active(i, 1)) << kAgents[i];
  LossAnnouncer announcer;
  announcer.announce(s, kAgents, "cam1", 0.5);
  EXPECT_TRUE(s.lost(1));
  EXPECT_FALSE(s.active(1, 1));
  for (std::size_t i : {0u, 2u, 3u}) EXPECT_TRUE(s.active(i, 1)) << kAgents[i];
  // The wake is for the current step only.
  for (std::size_t i : {0u, 2u, 3u}) s.report(i, 1000, false);
  s.deliver(0, 1);  // keeps the mission going
  ASSERT_TRUE(s.next_step().has_value());
  EXPECT_FALSE(s.active(2, 2));
}

TEST(LossAnnouncer, UnknownOrAlreadyLostAgentsGiveNoNotice) {
  LockstepScheduler s = idle_scheduler();
  LossAnnouncer announcer;
  EXPECT_TRUE(announcer.announce(s, kAgents, "cam9", 1.0).empty());
  for (std::size_t i = 0; i < kAgents.size(); ++i) EXPECT_FALSE(s.lost(i));
  for (std::size_t i : {0u, 1u, 2u}) EXPECT_FALSE(s.active(i, 1)) << "woken by an unknown agent's loss";
  EXPECT_EQ(announcer.announce(s, kAgents, "cam0", 1.0).size(), 3u);
  EXPECT_TRUE(announcer.announce(s, kAgents, "cam0", 1.5).empty());
}

TEST(LossAnnouncer, LaterLossesContinueTheSequenceAndSkipTheDead) {
  LockstepScheduler s = idle_scheduler();
  LossAnnouncer announcer;
  announcer.announce(s, kAgents, "cam0", 1.0);  // seq 0..2
  const std::vector<Envelope> second = announcer.announce(s, kAgents, "cam1", 2.0);
  ASSERT_EQ(second.size(), 2u);
  EXPECT_EQ(second[0].to, "gateway");
  EXPECT_EQ(second[0].seq, 3u);
  EXPECT_EQ(second[1].to, "ground_station");
  EXPECT_EQ(second[1].seq, 4u);
}
