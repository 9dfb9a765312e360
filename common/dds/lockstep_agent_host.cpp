#include "dds/lockstep_agent_host.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/lockstep/published_steps_log.hpp"
#include "covernet.h"
#include "dds/agent_liveliness.hpp"
#include "dds/cdr_bytes.hpp"
#include "dds/envelope_conversion.hpp"
#include "dds/impaired_outbox.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"
#include "dds/topic_names.hpp"
#include "dds/typed_reader.hpp"
#include "dds/typed_writer.hpp"

namespace covernet::dds {

using namespace std::chrono_literals;

struct LockstepAgentHost::Endpoints {
  Endpoints(const Participant& p, const std::string& agent)
      : alive(p, agent),
        ticks(p, topic::clock_tick, reliable_stream()),
        inbox(p, topic::envelope, reliable_stream()),
        outbox(p, topic::envelope, reliable_stream(), kCloseTimeout),
        done(p, topic::step_done, reliable_stream(), kCloseTimeout) {}
  // At stop the clock already holds every report and the mission is over, so
  // waiting long for acknowledgements (e.g. from the ghost of a killed peer,
  // still matched until its lease ends) only delays the exit.
  static constexpr std::chrono::milliseconds kCloseTimeout{500};
  AgentAliveBeacon alive;  // the clock learns of our death from its DDS liveliness
  Reader<msg::ClockTick> ticks;
  Reader<msg::Envelope> inbox;
  Writer<msg::Envelope> outbox;
  Writer<msg::StepDone> done;
};

LockstepAgentHost::LockstepAgentHost(const Participant& participant, core::Agent& agent,
                                     ClockMode mode)
    : participant_(participant), agent_(agent), mode_(mode) {}

LockstepAgentHost::~LockstepAgentHost() = default;

void require_within_writer_depth(const std::string& agent, const std::string& what, std::size_t envelopes) {
  if (envelopes <= static_cast<std::size_t>(qos::kStreamWriterDepth)) return;
  throw std::runtime_error(agent + ": " + what + " " + std::to_string(envelopes) + " envelopes, more than the " +
                           std::to_string(qos::kStreamWriterDepth) +
                           " a DDS writer keeps (qos::kStreamWriterDepth): a receiver could miss the oldest "
                           "and wait for ever, so nothing is sent");
}

namespace {
std::uint64_t expected_for(const msg::ClockTick& tick, const std::string& me) {
  for (const msg::SentCount& c : tick.expected()) {
    if (c.recipient() == me) return c.count();
  }
  return 0;
}
}  // namespace

AgentHostStats LockstepAgentHost::run() {
  const std::string& me = agent_.id();
  Endpoints io(participant_, me);
  AgentHostStats stats;
  ImpairedOutbox outbox(io.outbox);
  if (impairment_of_) outbox.impair(impairment_of_, transport_seed_);

  // A restarted agent resumes after the last step it committed.
  std::uint64_t last_step = agent_.resumed_after().value_or(kReadyStep);
  const std::uint64_t resumed_after = last_step;
  // The predecessor may have published its last steps and died before every
  // peer had them (a peer restarting just then, say): publish them again
  // before announcing ourselves (receivers drop what they consumed already),
  // and re-report the resumed step as it was.
  std::optional<msg::StepDone> logged_report;
  if (log_ && last_step != kReadyStep) {
    const std::vector<core::LoggedStep> logged = log_->load();
    std::size_t again = 0;
    for (const core::LoggedStep& step : logged) again += step.envelopes.size();
    require_within_writer_depth(me, "its last steps to publish again hold", again);
    for (const core::LoggedStep& step : logged) {
      for (const std::string& bytes : step.envelopes) io.outbox.write(from_cdr_bytes<msg::Envelope>(bytes));
      stats.republished += step.envelopes.size();
    }
    if (!logged.empty()) {
      logged_report = from_cdr_bytes<msg::StepDone>(logged.back().report);
      if (logged.back().step != last_step) {
        // Killed between committing the step and logging it, so nothing of
        // it went out: report it as sending nothing, with the counters of
        // the step before rather than none.
        logged_report->step(last_step);
        logged_report->sent().clear();
        logged_report->next_event_step(last_step + 1);
        logged_report->finished(false);
      }
    }
  }

  // The transport model's count goes on from the predecessor's.
  const std::uint64_t delayed_before = logged_report ? logged_report->counters().transport_delayed() : 0;

  msg::StepDone ready;
  ready.source(me);
  ready.step(kReadyStep);
  io.done.write(ready);
  spdlog::info("{}: ready, waiting for the clock", me);
  if (last_step != kReadyStep) {
    spdlog::info("{}: resuming after step {} ({} envelopes of its last steps published again)", me, last_step,
                 stats.republished);
  }

  // Envelopes addressed to us, by the step they were sent in, each once by
  // (sender, seq); those of later steps arrive early when a peer runs ahead.
  using EnvelopeKey = std::pair<std::string, std::uint64_t>;
  std::map<std::uint64_t, std::map<EnvelopeKey, msg::Envelope>> pending;
  // Per sender, the newest step we consumed envelopes of, and their seqs: an
  // older one, or one of those again, is a replay (a restarted writer's
  // history, a restarted sender's last step).
  struct Consumed {
    std::uint64_t step = 0;
    std::set<std::uint64_t> seqs;
  };
  std::map<std::string, Consumed> consumed;
  auto consume = [&](const msg::Envelope& e) {
    Consumed& c = consumed[e.from()];
    if (e.step() != c.step) c = Consumed{e.step(), {}};
    c.seqs.insert(e.seq());
  };
  std::vector<msg::Envelope> arrived;
  auto collect = [&] {
    arrived.clear();
    io.inbox.take(arrived);
    for (msg::Envelope& e : arrived) {
      if (e.to() != me) continue;
      // Our predecessor consumed everything sent before its last step.
      const bool before_restart = resumed_after != kReadyStep && e.step() < resumed_after;
      const auto c = consumed.find(e.from());
      const bool seen = c != consumed.end() &&
                        (e.step() < c->second.step || (e.step() == c->second.step && c->second.seqs.count(e.seq())));
      if (before_restart || seen) {
        ++stats.stale;
        continue;
      }
      const std::uint64_t step = e.step();
      EnvelopeKey key{e.from(), e.seq()};
      if (!pending[step].emplace(std::move(key), std::move(e)).second) ++stats.stale;
    }
  };

  // If the clock still waits for the resumed step's report, it gets one: the
  // logged original, or (killed before logging it) one that announces nothing
  // sent, since nothing was.
  std::vector<msg::ClockTick> ticks;
  bool resume_reported = false;
  auto stopping = [&] { return stop_flag_ && stop_flag_->load(); };
  for (;;) {
    if (stopping()) break;
    outbox.flush();
    ticks.clear();
    if (io.ticks.take(ticks) == 0) {
      io.ticks.wait(outbox.wait_bound(200ms));
      continue;
    }
    // Only the newest tick matters: a restarted process is replayed the history.
    const msg::ClockTick tick = ticks.back();
    if (tick.stop()) break;
    if (last_step != kReadyStep && tick.step() <= last_step) {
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
        io.done.write(done);
        resume_reported = true;
      }
      continue;
    }
    const auto& active = tick.active();
    if (mode_ == ClockMode::lockstep && std::find(active.begin(), active.end(), me) == active.end()) {
      last_step = tick.step();
      continue;
    }

    core::StepInput input;
    input.step = tick.step();
    input.time = tick.sim_time();
    std::vector<msg::Envelope> raw;
    auto take_step = [&](std::map<EnvelopeKey, msg::Envelope>& envelopes) {
      for (auto& [key, e] : envelopes) {
        consume(e);
        raw.push_back(std::move(e));
      }
    };
    if (mode_ == ClockMode::lockstep) {
      std::uint64_t expected = expected_for(tick, me);
      std::uint32_t revision = tick.revision();
      const auto wait_start = std::chrono::steady_clock::now();
      auto warn_at = wait_start + 5s;
      collect();
      while (pending[tick.previous_step()].size() < expected) {
        if (stopping()) return stats;
        io.inbox.wait(outbox.wait_bound(20ms));
        outbox.flush();
        collect();
        // A re-issued step may change what we wait for.
        ticks.clear();
        io.ticks.take(ticks);
        for (const msg::ClockTick& t : ticks) {
          if (t.step() == tick.step() && t.revision() > revision) {
            revision = t.revision();
            expected = expected_for(t, me);
          }
        }
        if (std::chrono::steady_clock::now() > warn_at) {
          spdlog::warn("{}: step {}: still waiting for {} of {} envelopes from step {}", me,
                       tick.step(), expected - pending[tick.previous_step()].size(), expected,
                       tick.previous_step());
          warn_at += 5s;
        }
      }
      take_step(pending[tick.previous_step()]);
      pending.erase(tick.previous_step());
    } else {
      collect();
      for (auto it = pending.begin(); it != pending.end() && it->first < tick.step();) {
        take_step(it->second);
        it = pending.erase(it);
      }
    }
    // Anything older than what this step consumes is a replay from before a restart.
    if (tick.previous_step() != kReadyStep) {
      for (auto it = pending.begin(); it != pending.end() && it->first <= tick.previous_step();) {
        stats.stale += it->second.size();
        it = pending.erase(it);
      }
    }
    for (const msg::Envelope& e : raw) {
      std::string error;
      if (std::optional<core::Envelope> env = from_idl(e, error)) {
        input.inbox.push_back(std::move(*env));
      } else {
        ++stats.malformed;
        spdlog::warn("{}: step {}: rejected envelope {}#{} from '{}': {}", me, tick.step(),
                     e.from(), e.seq(), e.from(), error);
      }
    }
    std::sort(input.inbox.begin(), input.inbox.end(), core::inbox_order);

    const core::StepOutput out = agent_.step(input);
    require_within_writer_depth(me, "step " + std::to_string(input.step) + " sends", out.outbox.size());
    std::vector<msg::Envelope> wire;
    wire.reserve(out.outbox.size());
    std::map<std::string, std::uint64_t> sent;
    for (const core::Envelope& e : out.outbox) {
      wire.push_back(to_idl(e, input.step));
      ++sent[e.to];
    }
    msg::StepDone done;
    done.source(me);
    done.step(input.step);
    done.next_event_step(out.next_event_step);
    done.finished(out.finished);
    for (const auto& [recipient, count] : sent) {
      msg::SentCount c;
      c.recipient(recipient);
      c.count(count);
      done.sent().push_back(c);
    }
    std::vector<std::string> encoded;
    encoded.reserve(wire.size());
    for (const msg::Envelope& w : wire) {
      encoded.push_back(to_cdr_bytes(w));
      outbox.plan(w, encoded.back().size());
    }
    core::AgentCounters counters = out.counters;
    counters.transport_delayed = delayed_before + outbox.delayed();
    done.counters(to_idl(counters));
    done.mscr(mscr_ ? mscr_() : 0.0);
    // Logged before anything leaves: whatever a peer may have seen of this
    // step, our successor can publish again.
    if (log_) log_->save(core::LoggedStep{input.step, std::move(encoded), to_cdr_bytes(done)});
    outbox.send_planned();
    if (hook_) hook_(input, out);
    io.done.write(done);
    last_step = input.step;
    ++stats.steps;
  }
  spdlog::info("{}: stopped after {} steps ({} malformed, {} stale envelopes)", me, stats.steps,
               stats.malformed, stats.stale);
  return stats;
}

}  // namespace covernet::dds
