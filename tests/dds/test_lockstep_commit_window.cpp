// A process killed between the two durable writes of a step: its store's
// commit and the host's log of what the step publishes. The host logs first
// and holds the store's commit until then, so either the step is durable in
// both (the successor publishes it again) or only in the log (the successor
// runs it again): the receiver gets each envelope once, in the step it would
// have had it in without the kill. In one process: "killing" an incarnation
// makes its store's commit throw (after or before the commit took), which
// ends its host mid-step, and deletes its participant.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/dtn/store_batch.hpp"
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

// Where the kill lands relative to the store's commit of step 1.
enum class Kill { none, before_commit, after_commit };

// A store with nothing in it but the last step it committed; the kill is a
// commit that throws (having committed first, or not).
class StepStore final : public core::Batchable {
 public:
  StepStore() : Batchable("step store") {}
  std::optional<std::uint64_t> committed;  // the last committed step
  std::uint64_t pending = 0;               // the step of the open batch
  Kill kill = Kill::none;
  std::atomic<bool> killed{false};

 private:
  void begin_batch() override {}
  void commit_batch() override {
    if (pending == 1 && kill == Kill::before_commit) die();
    committed = pending;
    if (pending == 1 && kill == Kill::after_commit) die();
  }
  void rollback_batch() noexcept override {}
  void die() {
    kill = Kill::none;
    killed = true;
    throw std::runtime_error("killed");
  }
};

struct Observed {
  std::mutex m;
  std::vector<core::Envelope> inbox_at_2;
  int steps_at_2 = 0;
};

// s wakes at step 1 and sends r three envelopes, committing each step to
// its store; r records what step 2 brings it.
class ScriptedAgent final : public core::Agent {
 public:
  ScriptedAgent(std::string id, StepStore* store, Observed* seen)
      : id_(std::move(id)),
        resumed_(store ? store->committed : std::nullopt),
        outbox_(id_),
        store_(store),
        seen_(seen) {}
  const std::string& id() const override { return id_; }
  std::optional<std::uint64_t> resumed_after() const override { return resumed_; }
  core::StepOutput step(const core::StepInput& in) override {
    core::StepOutput out;
    out.next_event_step = core::kNoEvent;
    out.finished = true;
    if (id_ == "s") {
      core::StoreBatch batch(*store_);
      store_->pending = in.step;
      if (in.step == 1) {
        for (int i = 0; i < 3; ++i) {
          core::Telemetry t{"probe", core::MotionSegment{0.0, 1.0, {1.0 * i, 0, 0}, {1.0 * i, 1, 0}}, "sent"};
          outbox_.send("r", in.time, t);
        }
      }
      batch.commit();
      if (in.step == 0) {
        out.next_event_step = 1;
        out.finished = false;
      }
    }
    if (id_ == "r" && in.step == 2) {
      std::lock_guard lock(seen_->m);
      seen_->inbox_at_2 = in.inbox;
      ++seen_->steps_at_2;
    }
    out.outbox = outbox_.take();
    return out;
  }

 private:
  std::string id_;
  std::optional<std::uint64_t> resumed_;
  core::Outbox outbox_;
  StepStore* store_;
  Observed* seen_;
};

using Incarnation = covernet::test::Incarnation<ScriptedAgent>;
using Stores = std::vector<core::Batchable*>;

// s is killed in step 1 where `kill` says and restarted from what its store
// committed and its log holds. Returns r's step-2 inbox.
std::vector<core::Envelope> run_mission(Kill kill, bool& finished, int& steps_at_2) {
  covernet::test::LockstepTempDir dir;
  core::PublishedStepsLog s_log(dir.path / "s-published.db");
  core::PublishedStepsLog r_log(dir.path / "r-published.db");
  StepStore store;
  store.kill = kill;
  Observed seen;
  std::mutex m;
  auto s = std::make_unique<Incarnation>("s", &s_log, Stores{&store}, &store, &seen);
  auto r = std::make_unique<Incarnation>("r", &r_log, Stores{}, nullptr, &seen);
  std::atomic<bool> done{false};
  // The "launcher": restarts s once its first incarnation died.
  std::thread restarter([&] {
    while (!done && !store.killed) std::this_thread::sleep_for(5ms);
    if (done) return;
    std::lock_guard lock(m);
    s.reset();
    s = std::make_unique<Incarnation>("s", &s_log, Stores{&store}, &store, &seen);
  });

  dds::Participant clock_participant({.name = dds::participant_name_for("clock")});
  dds::ClockOptions options;
  options.agents = {"s", "r"};
  options.run_key = covernet::test::lockstep_run_key();
  options.limit_step = 100;
  options.rejoin_timeout_s = 30;
  dds::LockstepClock clock(clock_participant, options);
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  finished = false;
  try {
    clock.run({}, [&]() -> std::string {
      return std::chrono::steady_clock::now() > deadline ? "the mission did not end" : "";
    });
    finished = true;
  } catch (const std::runtime_error&) {
  }
  clock.stop_agents();
  done = true;
  restarter.join();
  {
    std::lock_guard lock(m);
    s.reset();
  }
  r.reset();
  std::lock_guard lock(seen.m);
  steps_at_2 = seen.steps_at_2;
  return seen.inbox_at_2;
}

void expect_each_envelope_once(const std::vector<core::Envelope>& inbox) {
  ASSERT_EQ(inbox.size(), 3u) << "each of s's step-1 envelopes exactly once, in step 2";
  for (std::size_t i = 0; i < inbox.size(); ++i) {
    EXPECT_EQ(inbox[i].from, "s");
    EXPECT_EQ(inbox[i].seq, i);
  }
}

TEST(LockstepCommitWindow, WithoutAKillTheReceiverGetsTheStep) {
  bool finished = false;
  int steps = 0;
  const auto inbox = run_mission(Kill::none, finished, steps);
  ASSERT_TRUE(finished);
  EXPECT_EQ(steps, 1);
  expect_each_envelope_once(inbox);
}

// The step is in the log and in the store: the successor publishes it again.
TEST(LockstepCommitWindow, KilledRightAfterTheStoreCommittedTheStep) {
  bool finished = false;
  int steps = 0;
  const auto inbox = run_mission(Kill::after_commit, finished, steps);
  ASSERT_TRUE(finished) << "the mission hung";
  EXPECT_EQ(steps, 1);
  expect_each_envelope_once(inbox);
}

// The step is in the log only: the successor publishes the logged envelopes
// and runs the step again, which sends the same ones.
TEST(LockstepCommitWindow, KilledAfterTheLogBeforeTheStoreCommitted) {
  bool finished = false;
  int steps = 0;
  const auto inbox = run_mission(Kill::before_commit, finished, steps);
  ASSERT_TRUE(finished) << "the mission hung";
  EXPECT_EQ(steps, 1);
  expect_each_envelope_once(inbox);
}

}  // namespace
