#pragma once
// The mission clock on the bus (docs/model.md#time). Lockstep: publishes step k with the
// number of envelopes each agent must hold from the previous step, waits for
// every agent's step-done report, and lets the core scheduler pick the next
// step (skipping idle stretches). Real time: ticks at rate x wall time and
// never waits.

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/lockstep/schedule_lag.hpp"
#include "core/step/agent.hpp"
#include "core/step/rejection.hpp"
#include "dds/lockstep_agent_host.hpp"
#include "dds/mac_key.hpp"

namespace covernet::dds {

class Participant;

struct ClockOptions {
  std::vector<std::string> agents;  // every agent id that must report each step
  // The run's clock key: agent a's key is run_key->derive(a) (docs/security.md).
  // Ticks are signed with it, and step reports that fail it are dropped and
  // counted as forged_tick. Required: the constructor throws without it.
  std::optional<MacKey> run_key;
  double dt = 0.5;
  std::uint64_t limit_step = 0;
  bool skip_idle = true;
  ClockMode mode = ClockMode::lockstep;
  double rate = 1.0;  // real time: sim seconds per wall second
  double ready_timeout_s = 60.0;
  // Called before each tick is issued, with its step and the agents taking
  // part; returns the agents it (re)started just now (fault injection). In
  // lockstep the clock waits for their ready report before issuing the tick,
  // so a process killed and restarted between steps changes no result.
  using BeforeTickFn =
      std::function<std::vector<std::string>(std::uint64_t step, const std::vector<std::string>& active)>;
  BeforeTickFn before_tick;
  // When a process started by before_tick has not rejoined within
  // rejoin_timeout_s, the clock asks this to start it once more (true if it
  // did) rather than give up: now and then (Fast DDS 2.9, a participant
  // replacing a SIGKILLed one) the new process is never discovered.
  using RetryRejoinFn = std::function<bool(const std::string& agent)>;
  RetryRejoinFn retry_rejoin;
  double rejoin_timeout_s = 15.0;
  // Called after before_tick: the agents it just killed for good (a rope
  // camera without restart). The clock waits until DDS liveliness reports each
  // one lost (LivelinessMonitor), then has core::LossAnnouncer tell every live
  // agent in this very step, as `covernet sim` does from the same schedule.
  using KilledFn = std::function<std::vector<std::string>()>;
  KilledFn take_killed;
  double liveliness_timeout_s = 15.0;
  // Called whenever an agent announces itself mid-mission (it restarted), so
  // a launcher that restarted it on its own (--restart) knows it rejoined.
  std::function<void(const std::string& agent)> on_rejoin;
};

struct ClockStatus {
  std::uint64_t step = 0;
  double time = 0.0;
  std::uint64_t steps_executed = 0;
  std::uint64_t agent_steps = 0;  // ticks issued to agents: the work a run's cost follows
  double mscr = 0.0;  // the latest one any agent reported
  // Each agent's latest reported counters, plus the forged step reports in its
  // name the clock dropped (rejection forged_tick).
  std::map<std::string, core::AgentCounters> counters;
  std::vector<std::string> lost;  // agents declared dead, in order
  std::optional<double> lag_s;    // real time: how late the newest step done was
  // What the clock itself dropped: step reports whose claimed source did not
  // write them (core::rejection::kImpostor).
  core::Rejections rejections;
};

struct ClockResult {
  ClockStatus status;
  bool reached_limit = false;
  std::optional<core::ScheduleLagSummary> schedule_lag;  // real time only
  // When every agent had announced itself (the end of start-up).
  std::chrono::steady_clock::time_point ready_at;
};

class LockstepClock {
 public:
  LockstepClock(const Participant& participant, ClockOptions options);
  ~LockstepClock();

  // progress: after each step. abort: polled while waiting; returning a
  // non-empty reason stops the mission with std::runtime_error(reason).
  using ProgressFn = std::function<void(const ClockStatus&)>;
  using AbortFn = std::function<std::string()>;
  ClockResult run(const ProgressFn& progress, const AbortFn& abort);
  // Tells every agent to exit (also after an abort).
  void stop_agents();

 private:
  struct Endpoints;
  struct Session;
  ClockOptions options_;
  std::unique_ptr<Endpoints> io_;
};

}  // namespace covernet::dds
