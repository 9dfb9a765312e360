#include "transport_loss_plan.hpp"

#include "dds/transport_loss.hpp"

namespace covernet::cli {

std::map<std::string, std::vector<std::string>> transport_loss_environment(
    const std::vector<core::AgentSpec>& agents, const std::vector<HostLink>& links) {
  bool any = false;
  for (const HostLink& l : links) any = any || l.spec.packet_loss > 0.0;
  if (!any) return {};
  std::map<std::string, std::uint32_t> id_of;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    id_of[agents[i].id] = kClockParticipantId + 1 + static_cast<std::uint32_t>(i);
  }
  std::map<std::string, dds::TransportLoss> loss;
  for (const HostLink& l : links) {
    if (l.spec.packet_loss <= 0.0) continue;
    loss[l.a][id_of.at(l.b)] = l.spec.packet_loss;
    loss[l.b][id_of.at(l.a)] = l.spec.packet_loss;
  }
  std::map<std::string, std::vector<std::string>> env;
  for (const core::AgentSpec& a : agents) {
    std::vector<std::string>& e = env[a.id];
    e.push_back(std::string(dds::kParticipantIdEnv) + "=" + std::to_string(id_of.at(a.id)));
    if (auto it = loss.find(a.id); it != loss.end()) {
      e.push_back(std::string(dds::kTransportLossEnv) + "=" + dds::format_transport_loss(it->second));
    }
  }
  return env;
}

}  // namespace covernet::cli
