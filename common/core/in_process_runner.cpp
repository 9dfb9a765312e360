#include "core/in_process_runner.hpp"

#include <algorithm>
#include <utility>

namespace covernet::core {

InProcessRunner::InProcessRunner(std::vector<Agent*> agents, double dt, std::uint64_t limit_step,
                                 bool skip_idle)
    : agents_(std::move(agents)), dt_(dt), scheduler_(limit_step, skip_idle) {}

RunResult InProcessRunner::run(const ProgressFn& progress) {
  RunResult result;
  std::map<std::string, std::vector<Envelope>> inboxes;
  for (Agent* a : agents_) inboxes[a->id()];

  std::uint64_t step = 0;
  for (;;) {
    scheduler_.begin_step(step);
    std::map<std::string, std::vector<Envelope>> next_inboxes;
    StepInput input;
    input.step = step;
    input.time = static_cast<double>(step) * dt_;
    for (Agent* a : agents_) {
      input.inbox = std::exchange(inboxes[a->id()], {});
      std::sort(input.inbox.begin(), input.inbox.end(), inbox_order);
      StepOutput out = a->step(input);
      scheduler_.report(out.next_event_step, out.finished, out.outbox.size());
      result.counters[a->id()] = out.counters;
      for (Envelope& e : out.outbox) {
        if (inboxes.count(e.to) == 0) {
          ++result.undeliverable;
          continue;
        }
        next_inboxes[e.to].push_back(std::move(e));
      }
    }
    for (auto& [id, envelopes] : next_inboxes) inboxes[id] = std::move(envelopes);
    ++result.steps_executed;
    result.last_step = step;
    if (progress) progress(RunProgress{step, input.time, result.steps_executed});
    const std::optional<std::uint64_t> next = scheduler_.next_step();
    if (!next) break;
    step = *next;
  }
  result.reached_limit = scheduler_.reached_limit();
  return result;
}

}  // namespace covernet::core
