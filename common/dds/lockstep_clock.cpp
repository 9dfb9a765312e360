#include "dds/lockstep_clock.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <set>
#include <stdexcept>
#include <thread>

#include "core/lockstep/lockstep_scheduler.hpp"
#include "core/lockstep/loss_announcer.hpp"
#include "dds/agent_liveliness.hpp"
#include "covernet.h"
#include "dds/envelope_conversion.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"
#include "dds/topic_names.hpp"
#include "dds/typed_reader.hpp"
#include "dds/typed_writer.hpp"

namespace covernet::dds {

using namespace std::chrono_literals;

struct LockstepClock::Endpoints {
  explicit Endpoints(const Participant& p)
      : ticks(p, topic::clock_tick, reliable_stream(), std::chrono::milliseconds(500)),
        done(p, topic::step_done, reliable_stream()),
        notices(p, topic::envelope, reliable_stream(), std::chrono::milliseconds(500)),
        liveliness(p) {}
  Writer<msg::ClockTick> ticks;
  Reader<msg::StepDone> done;
  Writer<msg::Envelope> notices;  // AgentLost, from core::kClockSender
  LivelinessMonitor liveliness;
};

LockstepClock::LockstepClock(const Participant& participant, ClockOptions options)
    : options_(std::move(options)), io_(std::make_unique<Endpoints>(participant)) {}

LockstepClock::~LockstepClock() = default;

void LockstepClock::stop_agents() {
  msg::ClockTick tick;
  tick.stop(true);
  io_->ticks.write(tick);
  io_->ticks.wait_for_acknowledgments(2s);
}

ClockResult LockstepClock::run(const ProgressFn& progress, const AbortFn& abort) {
  const std::set<std::string> agents(options_.agents.begin(), options_.agents.end());
  auto check_abort = [&] {
    if (!abort) return;
    if (std::string reason = abort(); !reason.empty()) throw std::runtime_error(reason);
  };

  // Agents announce themselves once their endpoints exist; the first tick
  // waits for all of them, so a slow starter simply joins at step 0.
  std::set<std::string> ready;
  std::vector<msg::StepDone> reports;
  const auto ready_deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(options_.ready_timeout_s);
  std::vector<msg::StepDone> early;  // step-0 reports cannot come before tick 0, kept anyway
  while (ready.size() < agents.size()) {
    check_abort();
    if (std::chrono::steady_clock::now() > ready_deadline) {
      std::string missing;
      for (const std::string& a : agents) {
        if (!ready.count(a)) missing += (missing.empty() ? "" : ", ") + a;
      }
      throw std::runtime_error(fmt::format("agents not ready after {} s: {}", options_.ready_timeout_s, missing));
    }
    io_->done.wait(100ms);
    reports.clear();
    io_->done.take(reports);
    for (const msg::StepDone& d : reports) {
      if (d.step() == kReadyStep && agents.count(d.source())) ready.insert(d.source());
    }
  }
  spdlog::info("clock: all {} agents ready", agents.size());

  const bool lockstep = options_.mode == ClockMode::lockstep;
  // Between steps: wait until every process started just now has announced
  // itself. Nothing else can arrive then but stale re-reports, dropped.
  auto await_rejoin = [&](const std::vector<std::string>& started, std::uint64_t step) {
    std::set<std::string> missing(started.begin(), started.end());
    const auto timeout = std::chrono::duration<double>(options_.rejoin_timeout_s);
    auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!missing.empty()) {
      check_abort();
      if (std::chrono::steady_clock::now() > deadline) {
        const std::string& late = *missing.begin();
        if (!options_.retry_rejoin || !options_.retry_rejoin(late)) {
          throw std::runtime_error(
              fmt::format("{} did not rejoin within {} s after its restart", late, options_.rejoin_timeout_s));
        }
        spdlog::warn("clock: {} did not rejoin within {} s; started it again", late, options_.rejoin_timeout_s);
        deadline = std::chrono::steady_clock::now() + timeout;
      }
      io_->done.wait(50ms);
      reports.clear();
      io_->done.take(reports);
      for (const msg::StepDone& d : reports) {
        if (d.step() != kReadyStep) continue;
        missing.erase(d.source());
        if (options_.on_rejoin) options_.on_rejoin(d.source());
      }
    }
    if (!started.empty()) spdlog::info("clock: {} agent(s) rejoined before step {}", started.size(), step);
  };
  core::LockstepScheduler scheduler(options_.agents.size(), options_.limit_step,
                                    options_.skip_idle && lockstep);
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < options_.agents.size(); ++i) index[options_.agents[i]] = i;
  ClockResult result;
  ClockStatus& status = result.status;
  std::uint64_t step = 0;
  std::uint64_t previous = kReadyStep;
  const auto wall_start = std::chrono::steady_clock::now();
  core::LossAnnouncer announcer;
  // Declares the agents killed for good before this step lost, once DDS
  // liveliness confirms it; returns the notices sent, per recipient.
  auto announce_losses = [&](std::uint64_t previous_step, double t) {
    std::map<std::string, std::uint64_t> notices;
    if (!options_.take_killed) return notices;
    for (const std::string& dead : options_.take_killed()) {
      const auto deadline =
          std::chrono::steady_clock::now() + std::chrono::duration<double>(options_.liveliness_timeout_s);
      while (!io_->liveliness.wait_lost(dead, 50ms)) {
        check_abort();
        if (std::chrono::steady_clock::now() > deadline) {
          throw std::runtime_error(dead + " was killed but its DDS liveliness was not lost within " +
                                   std::to_string(options_.liveliness_timeout_s) + " s");
        }
      }
      for (const core::Envelope& e : announcer.announce(scheduler, options_.agents, dead, t)) {
        io_->notices.write(to_idl(e, previous_step));
        ++notices[e.to];
      }
      status.lost.push_back(dead);
      spdlog::info("clock: {} lost before step {}; told the other agents", dead, step);
    }
    return notices;
  };

  for (;;) {
    msg::ClockTick tick;
    tick.step(step);
    tick.sim_time(static_cast<double>(step) * options_.dt);
    tick.previous_step(previous);
    tick.stop(false);
    tick.revision(0);
    std::set<std::string> waiting;
    std::map<std::string, std::uint64_t> notices;  // loss notices sent for this step
    // The inbox each active agent must hold: everything announced, and the
    // loss notices. A sender killed after announcing publishes its last steps
    // again once restarted (LockstepAgentHost::keep_published_steps), so
    // nothing announced goes missing.
    auto fill_expected = [&] {
      tick.expected().clear();
      for (std::size_t i = 0; i < options_.agents.size(); ++i) {
        if (!scheduler.active(i, step)) continue;
        std::uint64_t n = scheduler.inbox(i);
        n += notices[options_.agents[i]];
        if (n == 0) continue;
        msg::SentCount c;
        c.recipient(options_.agents[i]);
        c.count(n);
        tick.expected().push_back(c);
      }
    };
    auto fill_active = [&] {
      waiting.clear();
      tick.active().clear();
      for (std::size_t i = 0; i < options_.agents.size(); ++i) {
        if (!scheduler.active(i, step)) continue;
        waiting.insert(options_.agents[i]);
        tick.active().push_back(options_.agents[i]);
      }
    };
    fill_active();
    fill_expected();
    if (!lockstep) {
      const auto due = wall_start + std::chrono::duration<double>(tick.sim_time() / options_.rate);
      std::this_thread::sleep_until(due);
    }
    if (options_.before_tick) {
      const std::vector<std::string> active(tick.active().begin(), tick.active().end());
      const std::vector<std::string> rejoining = options_.before_tick(step, active);
      if (lockstep) await_rejoin(rejoining, step);
      notices = announce_losses(previous, tick.sim_time());
      if (!notices.empty()) {
        fill_active();
        fill_expected();
      }
    }
    io_->ticks.write(tick);

    auto absorb = [&](const msg::StepDone& d) {
      auto agent = index.find(d.source());
      if (agent == index.end()) return;
      if (d.step() == kReadyStep) {
        // A process announcing itself mid-mission restarted: re-issue the step,
        // so that it finds the current tick newest in its replayed history.
        spdlog::warn("clock: {} restarted; re-issuing step {}", d.source(), step);
        if (options_.on_rejoin) options_.on_rejoin(d.source());
        tick.revision(tick.revision() + 1);
        io_->ticks.write(tick);
        return;
      }
      // A restarted agent re-reports the step it finished last (as logged,
      // counters included); in lockstep only the current step's reports count.
      if (lockstep && d.step() != step) return;
      status.counters[d.source()] = from_idl(d.counters());
      if (d.mscr() > 0.0) status.mscr = d.mscr();
      if (d.step() != step || !waiting.erase(d.source())) return;
      for (const msg::SentCount& c : d.sent()) {
        if (auto to = index.find(c.recipient()); to != index.end()) scheduler.deliver(to->second, c.count());
      }
      scheduler.report(agent->second, d.next_event_step(), d.finished());
    };
    if (lockstep) {
      auto warn_at = std::chrono::steady_clock::now() + 5s;
      while (!waiting.empty()) {
        check_abort();
        io_->done.wait(50ms);
        reports.clear();
        io_->done.take(reports);
        for (const msg::StepDone& d : reports) absorb(d);
        if (std::chrono::steady_clock::now() > warn_at) {
          spdlog::warn("clock: step {}: waiting for {} agent(s), e.g. {}", step, waiting.size(),
                       *waiting.begin());
          warn_at += 5s;
        }
      }
    } else {
      // Real time never waits: whoever has not reported yet counts as busy.
      check_abort();
      reports.clear();
      io_->done.take(reports);
      for (const msg::StepDone& d : reports) absorb(d);
      for (const std::string& a : waiting) scheduler.report(index[a], step + 1, false);
    }
    ++status.steps_executed;
    status.step = step;
    status.time = tick.sim_time();
    if (progress) progress(status);

    const std::optional<std::uint64_t> next = scheduler.next_step();
    if (!next) break;
    previous = step;
    step = *next;
  }
  result.reached_limit = scheduler.reached_limit();
  return result;
}

}  // namespace covernet::dds
