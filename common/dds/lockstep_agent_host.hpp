#pragma once
// Runs one core agent as a process on the bus: waits for the clock's tick,
// gathers exactly the envelopes vouched for it from the previous step, sorts
// them as `covernet sim` does, steps the agent, publishes what it sent and
// reports the step done. In real-time mode it takes whatever has arrived.
// With a published-steps log, a restarted process first publishes again what
// its predecessor published in its last two steps (and re-reports the last),
// so peers that restarted at the same time miss nothing; receivers take each
// envelope once, by (sender, step, sequence).

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/lockstep/transport_delay.hpp"
#include "core/step/agent.hpp"
#include "dds/mac_key.hpp"

namespace covernet::core {
class Batchable;
class PublishedStepsLog;
}  // namespace covernet::core

namespace covernet::dds {

class Participant;

enum class ClockMode { lockstep, realtime };

// The step number of the "ready" report an agent sends before its first step
// (and again after a restart, which is how the clock notices one).
inline constexpr std::uint64_t kReadyStep = ~std::uint64_t{0};

struct AgentHostStats {
  std::uint64_t steps = 0;
  std::uint64_t malformed = 0;     // envelopes from the bus that were not valid messages
  std::uint64_t stale = 0;         // envelopes consumed before (replayed after a restart), dropped
  std::uint64_t republished = 0;   // envelopes of the predecessor's last steps published again
  std::uint64_t forged_ticks = 0;  // ticks whose MAC failed, dropped (counted as forged_tick)
  std::uint64_t impostors = 0;     // envelopes and ticks whose claimed sender did not write them, dropped
  std::uint64_t unvouched = 0;     // envelopes the clock did not vouch for, dropped (unvouched_envelope)
  std::uint64_t refetches = 0;     // inbox readers made anew to read vouched envelopes again
};

// The envelope writer keeps its newest qos::kStreamWriterDepth samples and never
// blocks, so one step (or one republish after a restart) may publish at most that
// many: throws std::runtime_error naming the agent, `what` and the count otherwise.
void require_within_writer_depth(const std::string& agent, const std::string& what, std::size_t envelopes);

class LockstepAgentHost {
 public:
  // Called after each step with its output, before the step is reported done
  // (the ground station writes its timeline there).
  using StepHook = std::function<void(const core::StepInput&, const core::StepOutput&)>;
  // mscr: a value to report with each step done (the ground station's), or null.
  using MscrProbe = std::function<double()>;

  // clock_key: this agent's key (the run key derived for its id,
  // docs/security.md): it acts only on ticks signed with it and signs its reports.
  LockstepAgentHost(const Participant& participant, core::Agent& agent, ClockMode mode, MacKey clock_key);
  ~LockstepAgentHost();

  void on_step(StepHook hook) { hook_ = std::move(hook); }
  void report_mscr(MscrProbe probe) { mscr_ = std::move(probe); }
  // Polled while waiting: a set flag (e.g. from a SIGTERM handler) ends run().
  void stop_when(const std::atomic<bool>* flag) { stop_flag_ = flag; }
  // Logs each step's publications before they go out (and reads the log at
  // start). `stores`: the agent's stores, whose step commits are held until
  // the step is logged, so that no step is durable in a store and missing
  // from the log (a kill between the two would lose its envelopes and make
  // the run's timeline differ from sim's).
  void keep_published_steps(core::PublishedStepsLog* log, const std::vector<core::Batchable*>& stores = {});
  // Models the links' transport loss and bandwidth cap for envelopes to each
  // peer (processes sharing one network; --netns applies them to real packets).
  using ImpairmentOf = std::function<core::TransportImpairment(const std::string& to)>;
  void impair_transport(ImpairmentOf impairment_of, std::uint64_t seed) {
    impairment_of_ = std::move(impairment_of);
    transport_seed_ = seed;
  }

  // The agents this one exchanges envelopes with (the scenario's links): its
  // writers to them are made at start, and it announces itself ready only
  // once DDS matched them (and its peers' writers to it), or after
  // kLinkMatchTimeout at most, so that no step's envelope waits for discovery.
  void talk_to(std::vector<std::string> peers) { peers_ = std::move(peers); }
  static constexpr std::chrono::seconds kLinkMatchTimeout{30};

  // Returns when the clock says stop.
  AgentHostStats run();

 private:
  struct Endpoints;
  struct Session;
  const Participant& participant_;
  core::Agent& agent_;
  ClockMode mode_;
  MacKey clock_key_;
  StepHook hook_;
  MscrProbe mscr_;
  const std::atomic<bool>* stop_flag_ = nullptr;
  core::PublishedStepsLog* log_ = nullptr;
  std::vector<core::Batchable*> held_stores_;
  ImpairmentOf impairment_of_;
  std::uint64_t transport_seed_ = 0;
  std::vector<std::string> peers_;
};

}  // namespace covernet::dds
