#include "dds/lockstep_agent_host.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <vector>

#include "covernet.h"
#include "dds/agent_liveliness.hpp"
#include "dds/envelope_conversion.hpp"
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

  msg::StepDone ready;
  ready.source(me);
  ready.step(kReadyStep);
  io.done.write(ready);
  spdlog::info("{}: ready, waiting for the clock", me);

  // Envelopes addressed to us, by the step they were sent in; those of later
  // steps arrive early when a peer runs ahead of us.
  std::map<std::uint64_t, std::vector<msg::Envelope>> pending;
  std::vector<msg::Envelope> arrived;
  auto collect = [&] {
    arrived.clear();
    io.inbox.take(arrived);
    for (msg::Envelope& e : arrived) {
      if (e.to() == me) pending[e.step()].push_back(std::move(e));
    }
  };

  // A restarted agent resumes after the last step it committed; if the clock
  // still waits for that step's report, it gets one (what was sent before the
  // crash is unknown, so nothing is announced: custody retransmits the rest).
  std::uint64_t last_step = agent_.resumed_after().value_or(kReadyStep);
  if (last_step != kReadyStep) spdlog::info("{}: resuming after step {}", me, last_step);
  std::vector<msg::ClockTick> ticks;
  bool resume_reported = false;
  auto stopping = [&] { return stop_flag_ && stop_flag_->load(); };
  for (;;) {
    if (stopping()) break;
    ticks.clear();
    if (io.ticks.take(ticks) == 0) {
      io.ticks.wait(200ms);
      continue;
    }
    // Only the newest tick matters: a restarted process is replayed the history.
    const msg::ClockTick tick = ticks.back();
    if (tick.stop()) break;
    if (last_step != kReadyStep && tick.step() <= last_step) {
      if (tick.step() == last_step && !resume_reported) {
        msg::StepDone done;
        done.source(me);
        done.step(last_step);
        done.next_event_step(last_step + 1);
        done.finished(false);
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
    if (mode_ == ClockMode::lockstep) {
      std::uint64_t expected = expected_for(tick, me);
      std::uint32_t revision = tick.revision();
      const auto wait_start = std::chrono::steady_clock::now();
      auto warn_at = wait_start + 5s;
      collect();
      while (pending[tick.previous_step()].size() < expected) {
        if (stopping()) return stats;
        io.inbox.wait(20ms);
        collect();
        // A re-issued step (a sender restarted) may lower what we wait for.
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
      raw = std::move(pending[tick.previous_step()]);
    } else {
      collect();
      for (auto it = pending.begin(); it != pending.end() && it->first < tick.step();) {
        raw.insert(raw.end(), it->second.begin(), it->second.end());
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
    std::map<std::string, std::uint64_t> sent;
    for (const core::Envelope& e : out.outbox) {
      io.outbox.write(to_idl(e, input.step));
      ++sent[e.to];
    }
    if (hook_) hook_(input, out);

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
    done.counters(to_idl(out.counters));
    done.mscr(mscr_ ? mscr_() : 0.0);
    io.done.write(done);
    last_step = input.step;
    ++stats.steps;
  }
  spdlog::info("{}: stopped after {} steps ({} malformed, {} stale envelopes)", me, stats.steps,
               stats.malformed, stats.stale);
  return stats;
}

}  // namespace covernet::dds
