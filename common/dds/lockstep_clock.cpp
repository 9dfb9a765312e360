#include "dds/lockstep_clock.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

#include "core/lockstep/lockstep_scheduler.hpp"
#include "core/lockstep/loss_announcer.hpp"
#include "core/lockstep/realtime_pace.hpp"
#include "core/step/rejection.hpp"
#include "covernet.h"
#include "dds/agent_liveliness.hpp"
#include "dds/clock_message_auth.hpp"
#include "dds/envelope_conversion.hpp"
#include "dds/envelope_digest.hpp"
#include "dds/envelope_writers.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"
#include "dds/recipient_writers.hpp"
#include "dds/sender_check.hpp"
#include "dds/step_barrier.hpp"
#include "dds/topic_names.hpp"
#include "dds/typed_reader.hpp"
#include "dds/typed_writer.hpp"

namespace covernet::dds {

using namespace std::chrono_literals;

namespace {
const MacKey& required_run_key(const ClockOptions& options) {
  if (!options.run_key) throw std::invalid_argument("the lockstep clock needs the run's clock key");
  return *options.run_key;
}

// Per recipient, the envelopes of one step the clock vouches for.
using Vouched = std::map<std::string, std::vector<msg::VouchedEnvelope>>;

msg::VouchedEnvelope vouched_envelope(const std::string& from, std::uint64_t seq,
                                      const EnvelopeDigest& digest) {
  msg::VouchedEnvelope v;
  v.from(from);
  v.seq(seq);
  v.sha256(digest);
  return v;
}
}  // namespace

struct LockstepClock::Endpoints {
  Endpoints(const Participant& p, const ClockOptions& options)
      : ticks(p, topic::clock_tick, std::chrono::milliseconds(500)),
        done(p, topic::step_done, reliable_stream()),
        notices(p, std::chrono::milliseconds(500)),
        liveliness(p),
        senders(p) {
    for (const std::string& agent : options.agents)
      keys.emplace(agent, required_run_key(options).derive(agent));
  }
  // Signed for `agent` with its key: only the clock can make a tick it acts on.
  // It carries only what is vouched for to that agent, so signing it costs
  // what the agent's inbox does, not what everybody's does.
  void send_tick(const std::string& agent, const msg::ClockTick& tick, const Vouched* vouched = nullptr) {
    msg::ClockTick signed_tick = tick;
    if (vouched) {
      if (const auto it = vouched->find(agent); it != vouched->end()) signed_tick.vouched(it->second);
    }
    sign(signed_tick, agent, keys.at(agent));
    ticks.write(agent, signed_tick);
  }
  RecipientWriters<msg::ClockTick> ticks;  // one per agent: a tick wakes only whom it concerns
  Reader<msg::StepDone> done;
  EnvelopeWriters notices;  // AgentLost, from core::kClockSender
  LivelinessMonitor liveliness;
  std::map<std::string, MacKey> keys;  // per agent: run_key.derive(agent)
  SenderCheck senders;
};

// The tick writers are made now, so that discovery matches them while the
// agents start rather than when the first tick is due.
LockstepClock::LockstepClock(const Participant& participant, ClockOptions options)
    : options_(std::move(options)), io_(std::make_unique<Endpoints>(participant, options_)) {
  io_->ticks.open(options_.agents);
}

LockstepClock::~LockstepClock() = default;

void LockstepClock::stop_agents() {
  io_->liveliness.stop_watching();
  msg::ClockTick tick;
  tick.stop(true);
  for (const std::string& agent : options_.agents) io_->send_tick(agent, tick);
  io_->ticks.wait_for_acknowledgments(2s);
}

// What one run() works with: the scheduler that decides the steps, the
// barrier of the current one, and the tick being issued.
struct LockstepClock::Session {
  Session(LockstepClock& clock, const AbortFn& abort);

  void check_abort() const;
  const std::vector<msg::StepDone>& take_reports(std::chrono::milliseconds wait);
  void await_ready();
  void await_tick_links(std::chrono::steady_clock::time_point deadline);
  void await_rejoin(const std::vector<std::string>& started);
  std::map<std::string, std::uint64_t> announce_losses();
  void compose_tick(const std::map<std::string, std::uint64_t>& notices);
  void publish_tick(const std::string& also = {});
  void keep_real_time_pace() const;
  void apply_faults();
  bool authentic(const msg::StepDone& report);
  void count_forged(const std::string& agent, core::AgentCounters& counters) const;
  void absorb(const msg::StepDone& report);
  void await_reports();
  void take_reports_until_next_step();
  void record_step(const ProgressFn& progress);
  bool advance();
  double wall_s() const;

  const ClockOptions& options;
  Endpoints& io;
  const AbortFn& abort;
  const bool lockstep;
  core::LockstepScheduler scheduler;
  StepBarrier barrier;
  core::LossAnnouncer announcer;
  core::RealtimePace pace;  // real time only
  ClockResult result;
  std::uint64_t step = 0;
  std::uint64_t previous = kReadyStep;
  msg::ClockTick tick;
  // Lockstep: what the current tick vouches for to each recipient (sent in
  // the previous step, and the clock's loss notices), and what this step's
  // reports announce for the next one.
  Vouched vouched;
  Vouched sent_now;
  std::vector<msg::StepDone> reports;
  std::map<std::string, std::uint64_t> forged;  // step reports dropped, by the agent they claim
  std::chrono::steady_clock::time_point wall_start;
};

LockstepClock::Session::Session(LockstepClock& clock, const AbortFn& abort_fn)
    : options(clock.options_),
      io(*clock.io_),
      abort(abort_fn),
      lockstep(options.mode == ClockMode::lockstep),
      scheduler(options.agents.size(), options.limit_step, options.skip_idle && lockstep),
      barrier(options.agents, lockstep),
      pace(options.agents.size(), options.dt / options.rate) {}

void LockstepClock::Session::check_abort() const {
  if (!abort) return;
  if (std::string reason = abort(); !reason.empty()) throw std::runtime_error(reason);
}

// Only reports of mission agents that carry their source's MAC get through:
// anything else on the topic is nobody's report (a rogue participant's) and
// can neither end a step nor finish an agent.
const std::vector<msg::StepDone>& LockstepClock::Session::take_reports(std::chrono::milliseconds wait) {
  if (wait.count() > 0) io.done.wait(wait);
  reports.clear();
  std::vector<msg::StepDone> arrived;
  std::vector<ParticipantKey> writers;
  io.done.take(arrived, writers);
  for (std::size_t i = 0; i < arrived.size(); ++i) {
    if (io.senders.genuine(arrived[i].source(), writers[i])) {
      reports.push_back(std::move(arrived[i]));
      continue;
    }
    // Dropped before the barrier: a forged report can neither end a step
    // nor announce envelopes nobody sent.
    const std::uint64_t n = ++result.status.rejections[core::rejection::kImpostor];
    if (n % 1000 == 1) {
      spdlog::warn(
          "clock: dropped a step report claiming to come from '{}', written by participant {} ({} so far)",
          arrived[i].source(), to_string(writers[i]), n);
    }
  }
  std::erase_if(reports, [this](const msg::StepDone& d) { return !authentic(d); });
  return reports;
}

// A report in the name of no mission agent is ignored; one whose MAC fails
// under its claimed source's key is counted against that source.
bool LockstepClock::Session::authentic(const msg::StepDone& d) {
  const auto key = io.keys.find(d.source());
  if (key == io.keys.end()) return false;
  if (verify(d, key->second)) return true;
  const std::uint64_t n = ++forged[d.source()];
  if (n == 1 || n % 1000 == 0) {
    spdlog::warn("clock: dropped {} forged step report(s) claiming to be from {} (step {})", n, d.source(),
                 d.step());
  }
  core::AgentCounters& counters = result.status.counters[d.source()];
  ++counters.rejections[core::rejection::kForgedTick];
  ++counters.rejected;
  return false;
}

// An agent's reported counters do not know of the forgeries in its name.
void LockstepClock::Session::count_forged(const std::string& agent, core::AgentCounters& counters) const {
  const auto it = forged.find(agent);
  if (it == forged.end()) return;
  counters.rejections[core::rejection::kForgedTick] += it->second;
  counters.rejected += it->second;
}

// Agents announce themselves once DDS matched their links (the clock's
// endpoints, their peers'); the first tick waits for all of them, so a slow
// starter simply joins at step 0. Step-0 reports cannot come before tick 0;
// anything else is dropped. An agent's liveliness is watched from its ready
// report on (see LivelinessMonitor).
void LockstepClock::Session::await_ready() {
  const std::set<std::string> agents(options.agents.begin(), options.agents.end());
  std::set<std::string> ready;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                             std::chrono::duration<double>(options.ready_timeout_s));
  while (ready.size() < agents.size()) {
    check_abort();
    if (std::chrono::steady_clock::now() > deadline) {
      std::string missing;
      for (const std::string& a : agents) {
        if (!ready.count(a)) missing += (missing.empty() ? "" : ", ") + a;
      }
      throw std::runtime_error(
          fmt::format("agents not ready after {} s: {}", options.ready_timeout_s, missing));
    }
    for (const msg::StepDone& d : take_reports(100ms)) {
      if (d.step() == kReadyStep && agents.count(d.source()) && ready.insert(d.source()).second) {
        io.liveliness.watch(d.source());
      }
    }
  }
  await_tick_links(deadline);
  result.ready_at = std::chrono::steady_clock::now();
  spdlog::info("clock: all {} agents ready", agents.size());
}

// A tick written before its writer matched the agent's reader waits for
// discovery; with hundreds of clients of one Discovery Server that was once
// for good. So tick 0 waits until every tick writer is matched.
void LockstepClock::Session::await_tick_links(std::chrono::steady_clock::time_point deadline) {
  for (std::vector<std::string> unmatched = io.ticks.unmatched(); !unmatched.empty();
       unmatched = io.ticks.unmatched()) {
    check_abort();
    if (std::chrono::steady_clock::now() > deadline) {
      throw std::runtime_error(
          fmt::format("the clock's tick writer to {} (and {} more) matched no reader after {} s",
                      unmatched.front(), unmatched.size() - 1, options.ready_timeout_s));
    }
    std::this_thread::sleep_for(20ms);
  }
}

// Between steps: wait until every process started just now has announced
// itself. Nothing else can arrive then but stale re-reports, dropped.
void LockstepClock::Session::await_rejoin(const std::vector<std::string>& started) {
  std::set<std::string> missing(started.begin(), started.end());
  const auto timeout = std::chrono::duration<double>(options.rejoin_timeout_s);
  auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!missing.empty()) {
    check_abort();
    if (std::chrono::steady_clock::now() > deadline) {
      const std::string& late = *missing.begin();
      if (!options.retry_rejoin || !options.retry_rejoin(late)) {
        throw std::runtime_error(
            fmt::format("{} did not rejoin within {} s after its restart", late, options.rejoin_timeout_s));
      }
      spdlog::warn("clock: {} did not rejoin within {} s; started it again", late, options.rejoin_timeout_s);
      deadline = std::chrono::steady_clock::now() + timeout;
    }
    for (const msg::StepDone& d : take_reports(50ms)) {
      if (d.step() != kReadyStep) continue;
      missing.erase(d.source());
      io.liveliness.watch(d.source());
      if (options.on_rejoin) options.on_rejoin(d.source());
    }
  }
  if (!started.empty()) spdlog::info("clock: {} agent(s) rejoined before step {}", started.size(), step);
}

// Declares the agents killed for good before this step lost, once DDS
// liveliness confirms it; returns the notices sent, per recipient.
std::map<std::string, std::uint64_t> LockstepClock::Session::announce_losses() {
  std::map<std::string, std::uint64_t> notices;
  if (!options.take_killed) return notices;
  for (const std::string& dead : options.take_killed()) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(options.liveliness_timeout_s);
    while (!io.liveliness.wait_lost(dead, 50ms)) {
      check_abort();
      if (std::chrono::steady_clock::now() > deadline) {
        throw std::runtime_error(dead + " was killed but its DDS liveliness was not lost within " +
                                 std::to_string(options.liveliness_timeout_s) + " s");
      }
    }
    for (const core::Envelope& e : announcer.announce(scheduler, options.agents, dead, tick.sim_time())) {
      const msg::Envelope notice = to_idl(e, previous);
      io.notices.write(notice);
      vouched[e.to].push_back(vouched_envelope(notice.from(), notice.seq(), envelope_digest(notice)));
      ++notices[e.to];
    }
    result.status.lost.push_back(dead);
    if (const auto i = barrier.index_of(dead)) pace.lose(*i);
    spdlog::info("clock: {} lost before step {}; told the other agents", dead, step);
  }
  return notices;
}

// The agents taking part. The inbox each must hold is what `vouched` lists
// for it (send_tick): everything announced, and the loss notices. A sender
// killed after announcing publishes its last steps again once restarted
// (LockstepAgentHost::keep_published_steps), so nothing announced goes missing.
void LockstepClock::Session::compose_tick(const std::map<std::string, std::uint64_t>& notices) {
  tick.active().clear();
  for (std::size_t i = 0; i < options.agents.size(); ++i) {
    if (!scheduler.active(i, step)) continue;
    const std::string& agent = options.agents[i];
    tick.active().push_back(agent);
    std::uint64_t n = scheduler.inbox(i);
    if (const auto it = notices.find(agent); it != notices.end()) n += it->second;
    const auto v = vouched.find(agent);
    if (lockstep && n != (v == vouched.end() ? 0 : v->second.size())) {
      throw std::logic_error(fmt::format("clock: step {}: {} envelopes announced to {} but {} vouched for",
                                         step, n, agent, v == vouched.end() ? 0 : v->second.size()));
    }
  }
  barrier.open(step, tick.active());
}

// In lockstep only the agents that take part are woken (so a step costs what
// its work costs, not what the mission's size does), plus `also` (a restarted
// agent that must find the current step newest); in real time every agent
// steps every tick.
void LockstepClock::Session::publish_tick(const std::string& also) {
  if (!lockstep) {
    for (const std::string& agent : options.agents) io.send_tick(agent, tick);
    return;
  }
  bool also_done = also.empty();
  for (const std::string& agent : tick.active()) {
    io.send_tick(agent, tick, &vouched);
    also_done = also_done || agent == also;
  }
  if (!also_done) io.send_tick(also, tick, &vouched);
}

void LockstepClock::Session::keep_real_time_pace() const {
  if (lockstep) return;
  std::this_thread::sleep_until(wall_start + std::chrono::duration<double>(tick.sim_time() / options.rate));
}

// In lockstep a process (re)started here is waited for before the tick, so a
// kill and restart between steps changes no result.
void LockstepClock::Session::apply_faults() {
  if (!options.before_tick) return;
  const std::vector<std::string> active(tick.active().begin(), tick.active().end());
  const std::vector<std::string> rejoining = options.before_tick(step, active);
  if (lockstep) await_rejoin(rejoining);
  if (const auto notices = announce_losses(); !notices.empty()) compose_tick(notices);
}

void LockstepClock::Session::absorb(const msg::StepDone& d) {
  const StepBarrier::Report verdict = barrier.admit(d);
  switch (verdict) {
    case StepBarrier::Report::unknown:
    case StepBarrier::Report::other_step:
      return;
    case StepBarrier::Report::restarted:
      // Re-issued, so that the restarted process finds the current tick
      // newest in its replayed history.
      spdlog::warn("clock: {} restarted; re-issuing step {}", d.source(), step);
      if (options.on_rejoin) options.on_rejoin(d.source());
      tick.revision(tick.revision() + 1);
      publish_tick(d.source());
      return;
    case StepBarrier::Report::counters:
    case StepBarrier::Report::awaited:
      break;
  }
  if (!lockstep) pace.report(*barrier.index_of(d.source()), d.step(), d.finished(), wall_s());
  core::AgentCounters& counters = result.status.counters[d.source()];
  counters = from_idl(d.counters());
  count_forged(d.source(), counters);
  if (d.mscr() > 0.0) result.status.mscr = d.mscr();
  if (verdict != StepBarrier::Report::awaited) return;
  // The signed report says what it sent; the recipients' ticks vouch for exactly that.
  for (const msg::SentEnvelope& e : d.sent()) {
    const auto to = barrier.index_of(e.to());
    if (!to) continue;
    scheduler.deliver(*to, 1);
    if (lockstep && !scheduler.lost(*to))
      sent_now[e.to()].push_back(vouched_envelope(d.source(), e.seq(), e.sha256()));
  }
  scheduler.report(*barrier.index_of(d.source()), d.next_event_step(), d.finished());
}

void LockstepClock::Session::await_reports() {
  auto warn_at = std::chrono::steady_clock::now() + 5s;
  while (!barrier.complete()) {
    check_abort();
    for (const msg::StepDone& d : take_reports(50ms)) absorb(d);
    if (std::chrono::steady_clock::now() > warn_at) {
      spdlog::warn("clock: step {}: waiting for {} agent(s), e.g. {}", step, barrier.waiting().size(),
                   *barrier.waiting().begin());
      warn_at += 5s;
    }
  }
}

// Real time never waits for an agent: it takes reports as they come (each
// one's arrival times its step) until the next step is due, and whoever has
// not reported by then counts as busy.
void LockstepClock::Session::take_reports_until_next_step() {
  const auto next_due =
      wall_start + std::chrono::duration<double>(static_cast<double>(step + 1) * options.dt / options.rate);
  for (;;) {
    check_abort();
    for (const msg::StepDone& d : take_reports(0ms)) absorb(d);
    const auto now = std::chrono::steady_clock::now();
    if (now >= next_due) break;
    io.done.wait(std::min<std::chrono::nanoseconds>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(next_due - now), 50ms));
  }
  for (const std::string& a : barrier.waiting()) scheduler.report(*barrier.index_of(a), step + 1, false);
}

double LockstepClock::Session::wall_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
}

void LockstepClock::Session::record_step(const ProgressFn& progress) {
  ClockStatus& status = result.status;
  ++status.steps_executed;
  status.agent_steps += lockstep ? tick.active().size() : options.agents.size();
  status.step = step;
  status.time = tick.sim_time();
  if (!lockstep) {
    status.lag_s = pace.latest_lag_s();
    if (const std::optional<std::string> warning = pace.falling_behind(wall_s()))
      spdlog::warn("clock: {}", *warning);
  }
  if (progress) progress(status);
}

// Whether the mission goes on: the scheduler decides when it is done; in real
// time the same rule, read over late reports, can end it first.
bool LockstepClock::Session::advance() {
  if (!lockstep && pace.complete()) {
    result.schedule_lag = pace.lag_summary();
    return false;
  }
  const std::optional<std::uint64_t> next = scheduler.next_step();
  if (!next) {
    result.reached_limit = scheduler.reached_limit();
    if (!lockstep) result.schedule_lag = pace.lag_summary();
    return false;
  }
  previous = step;
  step = *next;
  vouched = std::move(sent_now);
  sent_now.clear();
  return true;
}

ClockResult LockstepClock::run(const ProgressFn& progress, const AbortFn& abort) {
  Session s(*this, abort);
  s.await_ready();
  s.wall_start = std::chrono::steady_clock::now();
  do {
    s.tick = msg::ClockTick{};
    s.tick.step(s.step);
    s.tick.sim_time(static_cast<double>(s.step) * options_.dt);
    s.tick.previous_step(s.previous);
    s.tick.stop(false);
    s.tick.revision(0);
    s.compose_tick({});
    s.keep_real_time_pace();
    s.apply_faults();
    s.publish_tick();
    if (s.lockstep) {
      s.await_reports();
    } else {
      s.take_reports_until_next_step();
    }
    s.record_step(progress);
  } while (s.advance());
  return s.result;
}

}  // namespace covernet::dds
