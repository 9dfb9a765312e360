#include "dds/step_barrier.hpp"

#include "dds/lockstep_agent_host.hpp"

namespace covernet::dds {

StepBarrier::StepBarrier(const std::vector<std::string>& agents, bool lockstep) : lockstep_(lockstep) {
  for (std::size_t i = 0; i < agents.size(); ++i) index_[agents[i]] = i;
}

void StepBarrier::open(std::uint64_t step, const std::vector<std::string>& active) {
  step_ = step;
  waiting_.clear();
  for (const std::string& agent : active) waiting_.insert(agent);
}

StepBarrier::Report StepBarrier::admit(const msg::StepDone& report) {
  if (!index_.count(report.source())) return Report::unknown;
  if (report.step() == kReadyStep) return Report::restarted;
  // A restarted agent re-reports the step it finished last (as logged,
  // counters included); in lockstep only the current step's reports count.
  if (lockstep_ && report.step() != step_) return Report::other_step;
  if (report.step() != step_ || waiting_.erase(report.source()) == 0) return Report::counters;
  return Report::awaited;
}

std::optional<std::size_t> StepBarrier::index_of(const std::string& agent) const {
  const auto it = index_.find(agent);
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

}  // namespace covernet::dds
