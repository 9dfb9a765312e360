#pragma once
// The step reports the lockstep clock waits for: which agents owe one for the
// current step, and what a report that arrives means for it. The one place a
// step report is accepted or turned away.

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "covernet.h"

namespace covernet::dds {

class StepBarrier {
 public:
  enum class Report {
    unknown,     // from no agent of the mission
    restarted,   // a ready report mid-mission: its sender restarted
    other_step,  // lockstep: a report of another step (a restarted agent's re-report)
    counters,    // carries counters, but the barrier owes nothing to it
    awaited,     // one the barrier waited for: the agent's step is done
  };

  // lockstep: only the current step's reports count; otherwise (real time)
  // any report updates counters.
  StepBarrier(const std::vector<std::string>& agents, bool lockstep);

  void open(std::uint64_t step, const std::vector<std::string>& active);
  Report admit(const msg::StepDone& report);
  std::optional<std::size_t> index_of(const std::string& agent) const;
  bool complete() const { return waiting_.empty(); }
  const std::set<std::string>& waiting() const { return waiting_; }
  std::uint64_t step() const { return step_; }

 private:
  std::map<std::string, std::size_t> index_;
  bool lockstep_;
  std::uint64_t step_ = 0;
  std::set<std::string> waiting_;
};

}  // namespace covernet::dds
