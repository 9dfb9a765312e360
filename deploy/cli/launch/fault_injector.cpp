#include "launch/fault_injector.hpp"

#include <signal.h>

#include <cstdio>

namespace covernet::cli {

FaultInjector::FaultInjector(std::vector<core::Fault> faults, double dt, bool lockstep,
                             ProcessGroup& children)
    : schedule_(std::move(faults), dt), dt_(dt), lockstep_(lockstep), children_(children) {}

std::string FaultInjector::unsupported(const std::vector<core::Fault>& faults, bool lockstep) {
  if (lockstep) return {};
  for (const core::Fault& f : faults) {
    if (f.permanent()) {
      return "the kill fault on '" + f.target +
             "' without restart_after needs --mode lockstep (in real time "
             "a process may be killed and restarted, or frozen: the clock would have to stop until DDS "
             "liveliness confirms the loss)";
    }
  }
  return {};
}

std::vector<std::string> FaultInjector::before_step(std::uint64_t step,
                                                    const std::vector<std::string>& active) {
  // Real time never waits for anybody: a fault lasts its full time there.
  const std::vector<core::FaultStep> due =
      schedule_.due(step, lockstep_ ? active : std::vector<std::string>{});
  std::vector<std::string> restarted;
  for (const core::FaultStep& f : due) {
    const double t = static_cast<double>(step) * dt_;
    std::fprintf(stderr, "covernet run: t = %.1f s: fault %zu: %s %s\n", t, f.fault, core::to_string(f.event),
                 f.target.c_str());
    switch (f.event) {
      case core::FaultEvent::kill:
        children_.kill_on_purpose(f.target);
        ++kills_;
        if (schedule_.faults()[f.fault].permanent()) killed_for_good_.push_back(f.target);
        break;
      case core::FaultEvent::restart:
        children_.restart(f.target);
        restarted.push_back(f.target);
        break;
      case core::FaultEvent::freeze:
        children_.signal(f.target, SIGSTOP);
        break;
      case core::FaultEvent::thaw:
        children_.signal(f.target, SIGCONT);
        break;
    }
    ++applied_;
  }
  return restarted;
}

bool FaultInjector::retry_restart(const std::string& agent) {
  if (retries_left_ == 0) return false;
  --retries_left_;
  std::fprintf(stderr, "covernet run: %s did not rejoin after its restart; starting it again\n",
               agent.c_str());
  children_.kill_on_purpose(agent);
  children_.restart(agent);
  return true;
}

void FaultInjector::finish() {
  for (const core::FaultStep& f : schedule_.finish()) {
    // A process killed for longer than the mission stays down; a frozen one
    // must run again to stop cleanly.
    if (f.event == core::FaultEvent::thaw) children_.signal(f.target, SIGCONT);
    std::fprintf(stderr, "covernet run: mission over during fault %zu (%s %s)\n", f.fault,
                 core::to_string(schedule_.faults()[f.fault].action), f.target.c_str());
  }
  for (std::size_t i : schedule_.never_started()) {
    const core::Fault& f = schedule_.faults()[i];
    std::fprintf(stderr,
                 "covernet run: fault %zu (%s %s at %.1f s) never came due: the mission ended first\n", i,
                 core::to_string(f.action), f.target.c_str(), f.at);
  }
}

}  // namespace covernet::cli
