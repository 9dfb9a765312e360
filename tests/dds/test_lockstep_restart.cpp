// The lockstep clock and agent hosts when processes restart (in one process:
// each agent has its own participant, "killing" it deletes its participant).
// The case that hung a mission: a sender publishes a step and reports it,
// then dies before a receiver that was restarting meanwhile has matched its
// writer. With the published-steps log, the sender's successor publishes the step
// again and the receiver steps with exactly that inbox.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/lockstep/published_steps_log.hpp"
#include "core/step/agent.hpp"
#include "core/step/outbox.hpp"
#include "dds/lockstep_agent_host.hpp"
#include "dds/lockstep_clock.hpp"
#include "dds/participant.hpp"
#include "lockstep_test_support.hpp"

namespace dds = covernet::dds;
namespace core = covernet::core;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

// What the receiver's step 1 got, shared by its incarnations.
struct Observed {
  std::mutex m;
  std::vector<core::Envelope> inbox_at_1;
  int steps_at_1 = 0;
};

// s sends three envelopes to r in step 0 and is done; r waits for them and
// records its step-1 inbox. `resumed` makes an incarnation that committed step 0.
class ScriptedAgent final : public core::Agent {
 public:
  ScriptedAgent(std::string id, std::optional<std::uint64_t> resumed, Observed* seen)
      : id_(std::move(id)), resumed_(resumed), outbox_(id_), seen_(seen) {}
  const std::string& id() const override { return id_; }
  std::optional<std::uint64_t> resumed_after() const override { return resumed_; }
  core::StepOutput step(const core::StepInput& in) override {
    core::StepOutput out;
    if (id_ == "s" && in.step == 0) {
      for (int i = 0; i < 3; ++i) {
        core::Telemetry t{"probe", core::MotionSegment{0.0, 1.0, {1.0 * i, 0, 0}, {1.0 * i, 1, 0}}, "sent"};
        outbox_.send("r", in.time, t);
      }
    }
    if (id_ == "r" && in.step == 1) {
      std::lock_guard lock(seen_->m);
      seen_->inbox_at_1 = in.inbox;
      ++seen_->steps_at_1;
    }
    out.outbox = outbox_.take();
    out.next_event_step = core::kNoEvent;
    out.finished = true;
    return out;
  }

 private:
  std::string id_;
  std::optional<std::uint64_t> resumed_;
  core::Outbox outbox_;
  Observed* seen_;
};

using Incarnation = covernet::test::Incarnation<ScriptedAgent>;
using NoStores = std::vector<core::Batchable*>;

// Before step 1: r dies and s dies (after its step-0 envelopes and report
// went out while r was gone), then both come back. Returns r's step-1 inbox.
std::vector<core::Envelope> run_mission(bool with_logs, std::chrono::seconds patience, bool& finished) {
  covernet::test::LockstepTempDir dir;
  std::optional<core::PublishedStepsLog> s_log, r_log;
  if (with_logs) {
    s_log.emplace(dir.path / "s-published.db");
    r_log.emplace(dir.path / "r-published.db");
  }
  Observed seen;
  auto s = std::make_unique<Incarnation>("s", s_log ? &*s_log : nullptr, NoStores{}, std::nullopt, &seen);
  auto r = std::make_unique<Incarnation>("r", r_log ? &*r_log : nullptr, NoStores{}, std::nullopt, &seen);

  dds::Participant clock_participant({.name = dds::participant_name_for("clock")});
  dds::ClockOptions options;
  options.agents = {"s", "r"};
  options.run_key = covernet::test::lockstep_run_key();
  options.limit_step = 100;
  options.rejoin_timeout_s = 30;
  options.before_tick = [&](std::uint64_t step, const std::vector<std::string>&) -> std::vector<std::string> {
    if (step != 1) return {};
    r.reset();  // gone before s's envelopes could be replayed to a new reader
    s.reset();
    s = std::make_unique<Incarnation>("s", s_log ? &*s_log : nullptr, NoStores{}, std::uint64_t{0}, &seen);
    r = std::make_unique<Incarnation>("r", r_log ? &*r_log : nullptr, NoStores{}, std::uint64_t{0}, &seen);
    return {"s", "r"};
  };
  dds::LockstepClock clock(clock_participant, options);
  const auto deadline = std::chrono::steady_clock::now() + patience;
  finished = false;
  try {
    clock.run({}, [&]() -> std::string {
      return std::chrono::steady_clock::now() > deadline ? "step 1 never completed" : "";
    });
    finished = true;
  } catch (const std::runtime_error&) {
  }
  clock.stop_agents();
  s.reset();
  r.reset();
  std::lock_guard lock(seen.m);
  return seen.inbox_at_1;
}

TEST(LockstepRestart, ASendersSuccessorPublishesItsLastStepAgain) {
  bool finished = false;
  const std::vector<core::Envelope> inbox = run_mission(/*with_logs=*/true, 30s, finished);
  ASSERT_TRUE(finished) << "the mission hung at step 1";
  ASSERT_EQ(inbox.size(), 3u) << "each of s's envelopes exactly once";
  for (std::size_t i = 0; i < inbox.size(); ++i) {
    EXPECT_EQ(inbox[i].from, "s");
    EXPECT_EQ(inbox[i].seq, i);
    const auto* t = std::get_if<core::Telemetry>(&inbox[i].payload);
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->motion.from.x, 1.0 * static_cast<double>(i));
  }
}

TEST(LockstepRestart, WithoutTheLogTheReceiverWaitsForever) {
  // The failure the log fixes, kept as a check that the scenario above
  // really loses the envelopes when nobody publishes them again.
  bool finished = true;
  const std::vector<core::Envelope> inbox = run_mission(/*with_logs=*/false, 4s, finished);
  EXPECT_FALSE(finished);
  EXPECT_TRUE(inbox.empty());
}

}  // namespace
