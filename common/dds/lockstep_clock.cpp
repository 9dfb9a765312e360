#include "dds/lockstep_clock.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <set>
#include <stdexcept>
#include <thread>

#include "core/lockstep_scheduler.hpp"
#include "covernet.h"
#include "dds/envelope_conversion.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"
#include "dds/topic_names.hpp"
#include "dds/typed_reader.hpp"
#include "dds/typed_writer.hpp"

namespace covernet::dds {

using namespace std::chrono_literals;

namespace {
constexpr std::uint64_t kReadyStep = ~std::uint64_t{0};
}

struct LockstepClock::Endpoints {
  explicit Endpoints(const Participant& p)
      : ticks(p, topic::clock_tick, reliable_stream()), done(p, topic::step_done, reliable_stream()) {}
  Writer<msg::ClockTick> ticks;
  Reader<msg::StepDone> done;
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
      throw std::runtime_error("agents not ready after " + std::to_string(options_.ready_timeout_s) +
                               " s: " + missing);
    }
    io_->done.wait(100ms);
    reports.clear();
    io_->done.take(reports);
    for (const msg::StepDone& d : reports) {
      if (d.step() == kReadyStep && agents.count(d.source())) ready.insert(d.source());
    }
  }
  spdlog::info("clock: all {} agents ready", agents.size());

  core::LockstepScheduler scheduler(options_.limit_step,
                                    options_.skip_idle && options_.mode == ClockMode::lockstep);
  ClockResult result;
  ClockStatus& status = result.status;
  std::uint64_t step = 0;
  std::uint64_t previous = kReadyStep;
  std::map<std::string, std::uint64_t> expected;
  const auto wall_start = std::chrono::steady_clock::now();

  for (;;) {
    msg::ClockTick tick;
    tick.step(step);
    tick.sim_time(static_cast<double>(step) * options_.dt);
    tick.previous_step(previous);
    tick.stop(false);
    for (const auto& [recipient, count] : expected) {
      msg::SentCount c;
      c.recipient(recipient);
      c.count(count);
      tick.expected().push_back(c);
    }
    if (options_.mode == ClockMode::realtime) {
      const auto due = wall_start + std::chrono::duration<double>(tick.sim_time() / options_.rate);
      std::this_thread::sleep_until(due);
    }
    io_->ticks.write(tick);

    scheduler.begin_step(step);
    expected.clear();
    std::set<std::string> reported;
    auto absorb = [&](const msg::StepDone& d) {
      if (!agents.count(d.source()) || d.step() == kReadyStep) return;
      status.counters[d.source()] = from_idl(d.counters());
      if (d.mscr() > 0.0) status.mscr = d.mscr();
      if (d.step() != step || reported.count(d.source())) return;
      reported.insert(d.source());
      std::uint64_t sent = 0;
      for (const msg::SentCount& c : d.sent()) {
        expected[c.recipient()] += c.count();
        sent += c.count();
      }
      scheduler.report(d.next_event_step(), d.finished(), sent);
    };
    if (options_.mode == ClockMode::lockstep) {
      auto warn_at = std::chrono::steady_clock::now() + 5s;
      while (reported.size() < agents.size()) {
        check_abort();
        io_->done.wait(50ms);
        reports.clear();
        io_->done.take(reports);
        for (const msg::StepDone& d : reports) absorb(d);
        if (std::chrono::steady_clock::now() > warn_at) {
          spdlog::warn("clock: step {}: {} of {} agents reported", step, reported.size(),
                       agents.size());
          warn_at += 5s;
        }
      }
    } else {
      check_abort();
      reports.clear();
      io_->done.take(reports);
      for (const msg::StepDone& d : reports) absorb(d);
      // Agents that have not caught up count as busy.
      for (const std::string& a : agents) {
        if (!reported.count(a)) scheduler.report(step + 1, false, 0);
      }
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
