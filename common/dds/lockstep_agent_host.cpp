#include "dds/lockstep_agent_host.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include "core/dtn/store_batch.hpp"
#include "core/lockstep/published_steps_log.hpp"
#include "core/step/outbox.hpp"
#include "core/step/rejection.hpp"
#include "covernet.h"
#include "dds/agent_liveliness.hpp"
#include "dds/cdr_bytes.hpp"
#include "dds/clock_message_auth.hpp"
#include "dds/envelope_conversion.hpp"
#include "dds/envelope_digest.hpp"
#include "dds/envelope_inbox.hpp"
#include "dds/envelope_writers.hpp"
#include "dds/impaired_outbox.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"
#include "dds/sender_check.hpp"
#include "dds/topic_names.hpp"
#include "dds/typed_reader.hpp"
#include "dds/typed_writer.hpp"

namespace covernet::dds {

using namespace std::chrono_literals;

struct LockstepAgentHost::Endpoints {
  Endpoints(const Participant& p, const std::string& agent)
      : alive(p, agent),
        ticks(p, topic::clock_tick_to(agent), reliable_stream()),
        inbox(p, topic::envelope_to(agent), reliable_stream()),
        outbox(p, kCloseTimeout),
        done(p, topic::step_done, reliable_stream(), kCloseTimeout),
        senders(p) {}
  // At stop the clock already holds every report and the mission is over, so
  // waiting long for acknowledgements (e.g. from the ghost of a killed peer,
  // still matched until its lease ends) only delays the exit.
  static constexpr std::chrono::milliseconds kCloseTimeout{500};
  AgentAliveBeacon alive;  // the clock learns of our death from its DDS liveliness
  Reader<msg::ClockTick> ticks;
  Reader<msg::Envelope> inbox;
  EnvelopeWriters outbox;
  Writer<msg::StepDone> done;
  SenderCheck senders;
};

LockstepAgentHost::LockstepAgentHost(const Participant& participant, core::Agent& agent, ClockMode mode,
                                     MacKey clock_key)
    : participant_(participant), agent_(agent), mode_(mode), clock_key_(clock_key) {}

LockstepAgentHost::~LockstepAgentHost() = default;

void LockstepAgentHost::keep_published_steps(core::PublishedStepsLog* log,
                                             const std::vector<core::Batchable*>& stores) {
  log_ = log;
  held_stores_.clear();
  for (core::Batchable* store : stores) {
    if (!store) continue;
    store->hold_commits();
    held_stores_.push_back(store);
  }
}

// An agent's Outbox carries what exceeds one step's bound over to the next
// steps, so a flood to it never makes it send more than a writer keeps.
static_assert(core::kMaxEnvelopesPerStep <= static_cast<std::size_t>(qos::kStreamWriterDepth));

void require_within_writer_depth(const std::string& agent, const std::string& what, std::size_t envelopes) {
  if (envelopes <= static_cast<std::size_t>(qos::kStreamWriterDepth)) return;
  throw std::runtime_error(agent + ": " + what + " " + std::to_string(envelopes) +
                           " envelopes, more than the " + std::to_string(qos::kStreamWriterDepth) +
                           " a DDS writer keeps (qos::kStreamWriterDepth): a receiver could miss the oldest "
                           "and wait for ever, so nothing is sent");
}

namespace {
// How long a vouched envelope may stay missing after an overflow before the
// senders' histories are read again.
constexpr std::chrono::seconds kRefetchAfter{1};

// What the clock vouches for to each recipient (docs/security.md#envelopes-vouched-by-the-clock).
msg::SentEnvelope sent_envelope(const msg::Envelope& e, const std::string& cdr_bytes) {
  msg::SentEnvelope s;
  s.to(e.to());
  s.seq(e.seq());
  s.sha256(digest_of_cdr(cdr_bytes));
  return s;
}
}  // namespace

// What one run() works with: the endpoints, the inbox, and where the agent
// stands in the mission (after a restart: where its predecessor stopped).
struct LockstepAgentHost::Session {
  explicit Session(LockstepAgentHost& host);

  bool stopping() const { return host.stop_flag_ && host.stop_flag_->load(); }
  void republish_logged_steps();
  std::vector<std::string> unmatched_links() const;
  void await_links();
  void announce_ready();
  void report(msg::StepDone done);
  std::vector<msg::ClockTick> take_authentic_ticks();
  std::optional<msg::ClockTick> await_tick();
  bool answer_replayed_tick(const msg::ClockTick& tick);
  bool sits_out(const msg::ClockTick& tick);
  void collect_inbox();
  void refetch_inbox(std::uint64_t step);
  std::size_t take_ticks(std::vector<msg::ClockTick>& ticks);
  bool genuine(const std::string& claimed, const ParticipantKey& writer, const char* what);
  std::optional<std::vector<msg::Envelope>> await_expected_envelopes(const msg::ClockTick& tick);
  std::vector<msg::Envelope> take_arrived_envelopes(const msg::ClockTick& tick);
  core::StepInput step_input(const msg::ClockTick& tick, const std::vector<msg::Envelope>& raw);
  msg::StepDone step_report(const core::StepInput& input, const core::StepOutput& out,
                            std::vector<msg::SentEnvelope> sent) const;
  void publish_step(const core::StepInput& input, const core::StepOutput& out);
  AgentHostStats counted() const {
    AgentHostStats counts = stats;
    counts.stale = inbox.stale();
    counts.unvouched = inbox.unvouched();
    return counts;
  }

  LockstepAgentHost& host;
  const std::string& me;
  Endpoints io;
  ImpairedOutbox outbox;
  AgentHostStats stats;
  // A restarted agent resumes after the last step it committed.
  std::uint64_t last_step;
  const std::uint64_t resumed_after;
  std::optional<msg::StepDone> logged_report;
  bool resume_reported = false;
  std::uint64_t delayed_before = 0;    // the transport model's count goes on from the predecessor's
  std::uint64_t forged_before = 0;     // so does the count of forged ticks
  std::uint64_t impostors_before = 0;  // and of impostors
  std::uint64_t unvouched_before = 0;  // and of envelopes the clock did not vouch for
  EnvelopeInbox inbox;
};

LockstepAgentHost::Session::Session(LockstepAgentHost& h)
    : host(h),
      me(h.agent_.id()),
      io(h.participant_, me),
      outbox(io.outbox),
      last_step(h.agent_.resumed_after().value_or(kReadyStep)),
      resumed_after(last_step),
      inbox(me, resumed_after) {
  if (host.impairment_of_) outbox.impair(host.impairment_of_, host.transport_seed_);
}

// The predecessor may have published its last steps and died before every
// peer had them (a peer restarting just then, say): publish them again
// before announcing ourselves (receivers drop what they consumed already),
// and re-report the resumed step as it was.
void LockstepAgentHost::Session::republish_logged_steps() {
  if (!host.log_ || last_step == kReadyStep) return;
  const std::vector<core::LoggedStep> logged = host.log_->load();
  std::size_t again = 0;
  for (const core::LoggedStep& step : logged) again += step.envelopes.size();
  require_within_writer_depth(me, "its last steps to publish again hold", again);
  for (const core::LoggedStep& step : logged) {
    for (const std::string& bytes : step.envelopes) io.outbox.write(from_cdr_bytes<msg::Envelope>(bytes));
    stats.republished += step.envelopes.size();
  }
  if (logged.empty()) return;
  // Killed after logging a step and before its store writes were durable:
  // that step runs again (its logged envelopes, just published again, are
  // what it sends again), and the resumed step's report is the one before.
  std::size_t resumed = logged.size() - 1;
  if (logged[resumed].step > last_step && resumed > 0) --resumed;
  logged_report = from_cdr_bytes<msg::StepDone>(logged[resumed].report);
  if (logged[resumed].step != last_step) {
    // The resumed step is not logged (a store from before its commits were
    // held, killed between the two): nothing of it went out, so report it
    // as sending nothing, with the counters of a logged step rather than none.
    logged_report->step(last_step);
    logged_report->sent().clear();
    logged_report->next_event_step(last_step + 1);
    logged_report->finished(false);
  }
  delayed_before = logged_report->counters().transport_delayed();
  for (const msg::RejectionCount& r : logged_report->counters().rejections()) {
    if (r.reason() == core::rejection::kForgedTick) forged_before = r.count();
    if (r.reason() == core::rejection::kImpostor) impostors_before = r.count();
    if (r.reason() == core::rejection::kUnvouchedEnvelope) unvouched_before = r.count();
  }
}

// What DDS has not matched yet of the links this agent needs from its first
// step on: the clock's tick writer and its readers of step reports and of
// liveliness, and both directions of every link to a peer.
std::vector<std::string> LockstepAgentHost::Session::unmatched_links() const {
  std::vector<std::string> missing;
  if (io.ticks.matched_count() == 0) missing.emplace_back("the clock's ticks");
  if (io.done.matched_count() == 0) missing.emplace_back("the clock's step reports");
  if (io.alive.matched_count() == 0) missing.emplace_back("the clock's liveliness monitor");
  for (const std::string& peer : io.outbox.unmatched()) missing.push_back("envelopes to " + peer);
  if (const std::size_t from = io.inbox.matched_count(); from < host.peers_.size()) {
    missing.push_back(
        fmt::format("envelopes from {} of {} peers", host.peers_.size() - from, host.peers_.size()));
  }
  return missing;
}

// Announcing ourselves before discovery matched our links would let the clock
// start a step whose samples then wait for discovery; with one Discovery
// Server and hundreds of clients, some waited for good.
void LockstepAgentHost::Session::await_links() {
  io.outbox.open(host.peers_);
  const auto start = std::chrono::steady_clock::now();
  auto warn_at = start + 5s;
  const auto listed = [](const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& i : items) out += (out.empty() ? "" : ", ") + i;
    return out;
  };
  for (std::vector<std::string> missing = unmatched_links(); !missing.empty(); missing = unmatched_links()) {
    if (stopping()) return;
    const auto now = std::chrono::steady_clock::now();
    if (now > start + kLinkMatchTimeout) {
      spdlog::warn("{}: announcing itself although DDS has not matched {} after {} s", me, listed(missing),
                   kLinkMatchTimeout.count());
      return;
    }
    if (now > warn_at) {
      spdlog::info("{}: waiting for DDS to match {}", me, listed(missing));
      warn_at += 5s;
    }
    std::this_thread::sleep_for(20ms);
  }
}

void LockstepAgentHost::Session::announce_ready() {
  msg::StepDone ready;
  ready.source(me);
  ready.step(kReadyStep);
  report(ready);
  spdlog::info("{}: ready, waiting for the clock", me);
  if (last_step != kReadyStep) {
    spdlog::info("{}: resuming after step {} ({} envelopes of its last steps published again)", me, last_step,
                 stats.republished);
  }
}

void LockstepAgentHost::Session::report(msg::StepDone done) {
  sign(done, host.clock_key_);
  io.done.write(done);
}

// Anyone on the domain can write to our tick topic; only what carries the
// clock's MAC for us is a tick (a forged one is counted, never acted on).
std::vector<msg::ClockTick> LockstepAgentHost::Session::take_authentic_ticks() {
  std::vector<msg::ClockTick> ticks;
  take_ticks(ticks);  // only those the clock's participant wrote
  const std::size_t before = ticks.size();
  std::erase_if(ticks, [this](const msg::ClockTick& t) { return !verify(t, me, host.clock_key_); });
  if (ticks.size() != before) {
    stats.forged_ticks += before - ticks.size();
    spdlog::warn("{}: dropped {} forged clock tick(s) ({} in all)", me, before - ticks.size(),
                 stats.forged_ticks);
  }
  return ticks;
}

// Only the newest tick matters: a restarted process is replayed the history.
// Newest by (step, revision), not by arrival: a genuine old tick sent again
// (replayed by a rogue that read it) must not hide the current one. A stop wins.
std::optional<msg::ClockTick> LockstepAgentHost::Session::await_tick() {
  outbox.flush();
  const std::vector<msg::ClockTick> ticks = take_authentic_ticks();
  if (ticks.empty()) {
    io.ticks.wait(outbox.wait_bound(200ms));
    return std::nullopt;
  }
  const auto newest = std::max_element(ticks.begin(), ticks.end(), [](const auto& a, const auto& b) {
    return std::tuple(a.stop(), a.step(), a.revision()) < std::tuple(b.stop(), b.step(), b.revision());
  });
  return *newest;
}

// A tick for a step we (or our predecessor) did already. If the clock still
// waits for the resumed step's report, it gets one: the logged original, or
// (killed before logging it) one that announces nothing sent, since nothing was.
bool LockstepAgentHost::Session::answer_replayed_tick(const msg::ClockTick& tick) {
  if (last_step == kReadyStep || tick.step() > last_step) return false;
  if (tick.step() == last_step && !resume_reported) {
    msg::StepDone done;
    if (logged_report) {
      done = *logged_report;
    } else {
      done.source(me);
      done.step(last_step);
      done.next_event_step(last_step + 1);
      done.finished(false);
    }
    report(done);
    resume_reported = true;
  }
  return true;
}

bool LockstepAgentHost::Session::sits_out(const msg::ClockTick& tick) {
  const auto& active = tick.active();
  if (host.mode_ != ClockMode::lockstep || std::find(active.begin(), active.end(), me) != active.end()) {
    return false;
  }
  last_step = tick.step();
  return true;
}

// Neither the agent nor the inbox's accounting ever sees what the claimed
// sender did not write: a forged envelope changes no count, only `impostors`.
bool LockstepAgentHost::Session::genuine(const std::string& claimed, const ParticipantKey& writer,
                                         const char* what) {
  if (io.senders.genuine(claimed, writer)) return true;
  if (stats.impostors++ % 1000 == 0) {
    spdlog::warn("{}: dropped {} claiming to come from '{}', written by participant {} ({} impostors so far)",
                 me, what, claimed, to_string(writer), stats.impostors);
  }
  return false;
}

void LockstepAgentHost::Session::collect_inbox() {
  std::vector<msg::Envelope> arrived;
  std::vector<ParticipantKey> writers;
  io.inbox.take(arrived, writers);
  for (std::size_t i = 0; i < arrived.size(); ++i) {
    if (genuine(arrived[i].from(), writers[i], "an envelope"))
      inbox.accept(std::move(arrived[i]), writers[i]);
  }
}

// The ticks the clock wrote, appended to `ticks`; how many.
std::size_t LockstepAgentHost::Session::take_ticks(std::vector<msg::ClockTick>& ticks) {
  std::vector<msg::ClockTick> arrived;
  std::vector<ParticipantKey> writers;
  io.ticks.take(arrived, writers);
  std::size_t n = 0;
  for (std::size_t i = 0; i < arrived.size(); ++i) {
    if (!genuine(core::kClockSender, writers[i], "a clock tick")) continue;
    ticks.push_back(std::move(arrived[i]));
    ++n;
  }
  return n;
}

// Lockstep: exactly the envelopes the tick vouches for from the previous step
// (by sender, seq and digest, so a forged one under a real (sender, seq) is
// no substitute for the real one). Empty when stopped while waiting.
std::optional<std::vector<msg::Envelope>> LockstepAgentHost::Session::await_expected_envelopes(
    const msg::ClockTick& tick) {
  const std::uint64_t previous = tick.previous_step();
  std::size_t expected = tick.vouched().size();
  std::uint32_t revision = tick.revision();
  auto warn_at = std::chrono::steady_clock::now() + 5s;
  auto refetch_at = std::chrono::steady_clock::now() + kRefetchAfter;
  inbox.vouch(previous, tick.vouched());
  collect_inbox();
  while (inbox.missing(previous) > 0) {
    if (stopping()) return std::nullopt;
    if (inbox.overflowed() > 0 && std::chrono::steady_clock::now() > refetch_at) {
      refetch_inbox(previous);
      refetch_at = std::chrono::steady_clock::now() + kRefetchAfter;
    }
    io.inbox.wait(outbox.wait_bound(20ms));
    outbox.flush();
    collect_inbox();
    // A re-issued step may change what we wait for.
    for (const msg::ClockTick& t : take_authentic_ticks()) {
      if (t.step() == tick.step() && t.revision() > revision) {
        revision = t.revision();
        expected = t.vouched().size();
        inbox.vouch(previous, t.vouched());
      }
    }
    if (std::chrono::steady_clock::now() > warn_at) {
      spdlog::warn(
          "{}: step {}: still waiting for {} of {} envelopes from step {} ({} forged candidates dropped)", me,
          tick.step(), inbox.missing(previous), expected, previous, inbox.unvouched());
      warn_at += 5s;
    }
  }
  return inbox.take_step(previous);
}

// A vouched envelope may have been turned away before its tick came, when
// forgeries from several participants had filled its places: a new reader
// gets every writer's history again (TRANSIENT_LOCAL), and now that the step
// is vouched for, each arrival is checked against it (replays of consumed
// steps are stale). Happens only after an overflow, so never in a normal run.
void LockstepAgentHost::Session::refetch_inbox(std::uint64_t step) {
  spdlog::warn(
      "{}: step {}: {} vouched envelope(s) missing after forged candidates filled their places; "
      "reading the senders' histories again",
      me, step, inbox.missing(step));
  io.inbox = Reader<msg::Envelope>(host.participant_, topic::envelope_to(me), reliable_stream());
  ++stats.refetches;
}

// Real time takes whatever has arrived.
std::vector<msg::Envelope> LockstepAgentHost::Session::take_arrived_envelopes(const msg::ClockTick& tick) {
  collect_inbox();
  return inbox.take_before(tick.step());
}

core::StepInput LockstepAgentHost::Session::step_input(const msg::ClockTick& tick,
                                                       const std::vector<msg::Envelope>& raw) {
  core::StepInput input;
  input.step = tick.step();
  input.time = tick.sim_time();
  for (const msg::Envelope& e : raw) {
    std::string error;
    if (std::optional<core::Envelope> env = from_idl(e, error)) {
      input.inbox.push_back(std::move(*env));
    } else {
      ++stats.malformed;
      spdlog::warn("{}: step {}: rejected envelope {}#{} from '{}': {}", me, tick.step(), e.from(), e.seq(),
                   e.from(), error);
    }
  }
  std::sort(input.inbox.begin(), input.inbox.end(), core::inbox_order);
  return input;
}

msg::StepDone LockstepAgentHost::Session::step_report(const core::StepInput& input,
                                                      const core::StepOutput& out,
                                                      std::vector<msg::SentEnvelope> sent) const {
  msg::StepDone done;
  done.source(me);
  done.step(input.step);
  done.next_event_step(out.next_event_step);
  done.finished(out.finished);
  done.sent(std::move(sent));
  core::AgentCounters counters = out.counters;
  counters.transport_delayed = delayed_before + outbox.delayed();
  if (const std::uint64_t forged = forged_before + stats.forged_ticks; forged > 0) {
    counters.rejections[core::rejection::kForgedTick] += forged;
    counters.rejected += forged;
  }
  if (const std::uint64_t impostors = impostors_before + stats.impostors; impostors > 0) {
    counters.rejections[core::rejection::kImpostor] = impostors;  // the agent never counts this reason
    counters.rejected += impostors;
  }
  if (const std::uint64_t unvouched = unvouched_before + inbox.unvouched(); unvouched > 0) {
    counters.rejections[core::rejection::kUnvouchedEnvelope] = unvouched;  // nor this one
    counters.rejected += unvouched;
  }
  done.counters(to_idl(counters));
  done.mscr(host.mscr_ ? host.mscr_() : 0.0);
  return done;
}

void LockstepAgentHost::Session::publish_step(const core::StepInput& input, const core::StepOutput& out) {
  require_within_writer_depth(me, "step " + std::to_string(input.step) + " sends", out.outbox.size());
  std::vector<std::string> encoded;
  std::vector<msg::SentEnvelope> sent;
  encoded.reserve(out.outbox.size());
  sent.reserve(out.outbox.size());
  for (const core::Envelope& e : out.outbox) {
    const msg::Envelope w = to_idl(e, input.step);
    encoded.push_back(to_cdr_bytes(w));
    sent.push_back(sent_envelope(w, encoded.back()));
    outbox.plan(w, encoded.back().size());
  }
  const msg::StepDone done = step_report(input, out, std::move(sent));
  // Logged before the step's store writes are durable and before anything
  // leaves: whatever a peer may have seen of this step, and every step the
  // store has, our successor can publish again.
  if (host.log_) host.log_->save(core::LoggedStep{input.step, std::move(encoded), to_cdr_bytes(done)});
  for (core::Batchable* store : host.held_stores_) store->release_held();
  outbox.send_planned();
  if (host.hook_) host.hook_(input, out);
  report(done);
  last_step = input.step;
  ++stats.steps;
}

AgentHostStats LockstepAgentHost::run() {
  Session s(*this);
  s.republish_logged_steps();
  s.await_links();
  s.announce_ready();
  while (!s.stopping()) {
    const std::optional<msg::ClockTick> tick = s.await_tick();
    if (!tick) continue;
    if (tick->stop()) break;
    if (s.answer_replayed_tick(*tick) || s.sits_out(*tick)) continue;
    std::vector<msg::Envelope> raw;
    if (mode_ == ClockMode::lockstep) {
      std::optional<std::vector<msg::Envelope>> expected = s.await_expected_envelopes(*tick);
      if (!expected) return s.counted();
      raw = std::move(*expected);
    } else {
      raw = s.take_arrived_envelopes(*tick);
    }
    // Anything older than what this step consumes is a replay from before a restart.
    if (tick->previous_step() != kReadyStep) s.inbox.drop_up_to(tick->previous_step());
    const core::StepInput input = s.step_input(*tick, raw);
    s.publish_step(input, agent_.step(input));
  }
  const AgentHostStats stats = s.counted();
  spdlog::info("{}: stopped after {} steps ({} malformed, {} stale, {} unvouched envelopes, {} impostors)",
               s.me, stats.steps, stats.malformed, stats.stale, stats.unvouched, stats.impostors);
  return stats;
}

}  // namespace covernet::dds
