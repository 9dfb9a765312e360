#pragma once
// Runs agents in lockstep inside one process with in-memory queues: the
// reference execution (`covernet sim`) that the distributed run must equal.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/lockstep/lockstep_scheduler.hpp"
#include "core/step/agent.hpp"

namespace covernet::core {

struct RunProgress {
  std::uint64_t step = 0;
  double time = 0.0;
  std::uint64_t steps_executed = 0;
  // Every agent's counters after its latest step; valid during the call.
  const std::map<std::string, AgentCounters>* counters = nullptr;
  double mscr = 0.0;  // the area mission's, filled in by its simulation; 0 for other kinds
};

struct RunResult {
  std::uint64_t steps_executed = 0;
  std::uint64_t last_step = 0;
  bool reached_limit = false;
  std::uint64_t undeliverable = 0;  // envelopes addressed to no known agent
  std::map<std::string, AgentCounters> counters;
};

class InProcessRunner {
 public:
  InProcessRunner(std::vector<Agent*> agents, double dt, std::uint64_t limit_step, bool skip_idle);

  // Called before each step: the agents that died just before it (for good).
  // They are marked lost and every other agent is told in that step.
  using LossFn = std::function<std::vector<std::string>(std::uint64_t step)>;
  void on_losses(LossFn fn) { losses_ = std::move(fn); }

  // Called after each agent's step with what it sent and counted, before its
  // envelopes are routed (the in-process stand-in for watching the bus).
  using ObserveFn = std::function<void(const std::string& agent, std::uint64_t step, const StepOutput&)>;
  void on_step_output(ObserveFn fn) { observe_ = std::move(fn); }

  using ProgressFn = std::function<void(const RunProgress&)>;
  // progress is called after every executed step.
  RunResult run(const ProgressFn& progress = {});

 private:
  std::vector<Agent*> agents_;
  double dt_;
  LockstepScheduler scheduler_;
  LossFn losses_;
  ObserveFn observe_;
};

}  // namespace covernet::core
