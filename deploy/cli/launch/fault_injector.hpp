#pragma once
// Executes a scenario's faults on the launcher's children at the right sim
// time: the clock calls before_step() before it issues each tick, and the
// injector kills (SIGKILL), restarts, freezes (SIGSTOP) or thaws (SIGCONT)
// processes as the core FaultSchedule says. In lockstep a fault also ends
// before a step that needs its target, so results equal `covernet sim`.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/mission/fault_schedule.hpp"
#include "launch/process_group.hpp"

namespace covernet::cli {

class FaultInjector {
 public:
  FaultInjector(std::vector<core::Fault> faults, double dt, bool lockstep, ProcessGroup& children);

  // Why these faults cannot run in this mode, or "" if they can. Real time
  // takes freezes and kills with a restart, not a kill for good: the clock
  // must see the process's DDS liveliness lost before it tells the others,
  // and a clock ticking in wall time cannot stop for that.
  static std::string unsupported(const std::vector<core::Fault>& faults, bool lockstep);

  // Applies what falls due before `step`; returns the agents it restarted.
  std::vector<std::string> before_step(std::uint64_t step, const std::vector<std::string>& active);
  // The agents killed for good (no restart) since the last call.
  std::vector<std::string> take_killed_for_good() { return std::exchange(killed_for_good_, {}); }
  // A restarted process that never rejoined: kill and start it again, up to
  // three times per mission; false once those are used up.
  bool retry_restart(const std::string& agent);
  // At the mission's end: thaws frozen processes, and says which faults never came due.
  void finish();
  bool killed_any() const { return kills_ > 0; }
  std::size_t applied() const { return applied_; }

 private:
  core::FaultSchedule schedule_;
  double dt_;
  bool lockstep_;
  ProcessGroup& children_;
  std::size_t applied_ = 0;
  std::size_t kills_ = 0;
  int retries_left_ = 3;
  std::vector<std::string> killed_for_good_;
};

}  // namespace covernet::cli
