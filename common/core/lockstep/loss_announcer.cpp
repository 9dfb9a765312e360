#include "core/lockstep/loss_announcer.hpp"

namespace covernet::core {

std::vector<Envelope> LossAnnouncer::announce(LockstepScheduler& scheduler,
                                              const std::vector<std::string>& agents, const std::string& lost,
                                              double t) {
  std::vector<Envelope> out;
  std::size_t index = agents.size();
  for (std::size_t i = 0; i < agents.size(); ++i) {
    if (agents[i] == lost) index = i;
  }
  if (index == agents.size() || scheduler.lost(index)) return out;
  scheduler.lose(index);
  for (std::size_t i = 0; i < agents.size(); ++i) {
    if (scheduler.lost(i)) continue;
    scheduler.wake(i);
    out.push_back(Envelope{kClockSender, agents[i], next_seq_++, t, AgentLost{lost}});
  }
  return out;
}

}  // namespace covernet::core
