#pragma once
// When the launcher applies a mission's faults, in clock steps. A fault starts
// before the first issued step at or after its `at`, and ends (restart / thaw)
// before the first issued step at or after at + duration. With `needed`, it
// also ends early before a step in which its target takes part: in lockstep
// the clock cannot run that step without the process, and the result does not
// change, because the agent was idle (it promised so) while it was down.
// Pure bookkeeping, no processes: the launcher executes what due() returns.

#include <cstdint>
#include <string>
#include <vector>

#include "core/mission/fault.hpp"

namespace covernet::core {

enum class FaultEvent { kill, restart, freeze, thaw };

struct FaultStep {
  FaultEvent event = FaultEvent::kill;
  std::string target;
  std::size_t fault = 0;  // index into faults()
  friend bool operator==(const FaultStep&, const FaultStep&) = default;
};

const char* to_string(FaultEvent event);

class FaultSchedule {
 public:
  FaultSchedule(std::vector<Fault> faults, double dt);

  // What to do, in order, before the clock issues `step` (steps only grow).
  // `needed`: agents that take part in the step (lockstep); empty in real time.
  std::vector<FaultStep> due(std::uint64_t step, const std::vector<std::string>& needed);
  // Ends every fault still in progress (at the mission's end), in order.
  std::vector<FaultStep> finish();

  const std::vector<Fault>& faults() const { return faults_; }
  std::uint64_t start_step(std::size_t fault) const;
  std::uint64_t end_step(std::size_t fault) const;
  // Faults whose start never came due (the mission ended before).
  std::vector<std::size_t> never_started() const;

 private:
  enum class Phase { waiting, active, over };
  static FaultEvent start_event(const Fault& f);
  static FaultEvent end_event(const Fault& f);

  std::vector<Fault> faults_;
  double dt_;
  std::vector<Phase> phase_;
};

}  // namespace covernet::core
