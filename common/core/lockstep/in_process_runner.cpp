#include "core/lockstep/in_process_runner.hpp"

#include <algorithm>
#include <utility>

#include "core/lockstep/loss_announcer.hpp"

namespace covernet::core {

InProcessRunner::InProcessRunner(std::vector<Agent*> agents, double dt, std::uint64_t limit_step,
                                 bool skip_idle)
    : agents_(std::move(agents)), dt_(dt), scheduler_(agents_.size(), limit_step, skip_idle) {}

RunResult InProcessRunner::run(const ProgressFn& progress) {
  RunResult result;
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < agents_.size(); ++i) index[agents_[i]->id()] = i;
  std::vector<std::vector<Envelope>> inboxes(agents_.size());
  std::vector<std::string> ids;
  for (Agent* a : agents_) ids.push_back(a->id());
  LossAnnouncer announcer;

  std::uint64_t step = 0;
  for (;;) {
    std::vector<std::vector<Envelope>> next_inboxes(agents_.size());
    StepInput input;
    input.step = step;
    input.time = static_cast<double>(step) * dt_;
    if (losses_) {
      for (const std::string& lost : losses_(step)) {
        for (Envelope& e : announcer.announce(scheduler_, ids, lost, input.time)) {
          inboxes[index.at(e.to)].push_back(std::move(e));
        }
        if (auto it = index.find(lost); it != index.end()) inboxes[it->second].clear();
      }
    }
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      if (!scheduler_.active(i, step)) continue;
      input.inbox = std::exchange(inboxes[i], {});
      std::sort(input.inbox.begin(), input.inbox.end(), inbox_order);
      StepOutput out = agents_[i]->step(input);
      scheduler_.report(i, out.next_event_step, out.finished);
      result.counters[agents_[i]->id()] = out.counters;
      if (observe_) observe_(agents_[i]->id(), step, out);
      for (Envelope& e : out.outbox) {
        auto to = index.find(e.to);
        if (to == index.end()) {
          ++result.undeliverable;
          continue;
        }
        scheduler_.deliver(to->second, 1);
        next_inboxes[to->second].push_back(std::move(e));
      }
    }
    inboxes = std::move(next_inboxes);
    ++result.steps_executed;
    result.last_step = step;
    if (progress) progress(RunProgress{step, input.time, result.steps_executed, &result.counters});
    const std::optional<std::uint64_t> next = scheduler_.next_step();
    if (!next) break;
    step = *next;
  }
  result.reached_limit = scheduler_.reached_limit();
  return result;
}

}  // namespace covernet::core
