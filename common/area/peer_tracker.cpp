#include "area/peer_tracker.hpp"

#include "core/step/agent_state_json.hpp"

#include <algorithm>

namespace covernet::core {

void PeerTracker::update(const std::string& peer, const Telemetry& telemetry) {
  peers_[peer] = telemetry.motion;
}

std::optional<Vec3> PeerTracker::position_at(const std::string& peer, double t) const {
  auto it = peers_.find(peer);
  if (it == peers_.end()) return std::nullopt;
  // Outside its span a segment clamps to its nearest end, the best knowledge
  // (the protocol publishes the next segment before a peer needs it).
  return it->second.position_at(t);
}

nlohmann::json PeerTracker::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [peer, segment] : peers_) j[peer] = state_json::segment(segment);
  return j;
}

void PeerTracker::restore(const nlohmann::json& j) {
  peers_.clear();
  for (const auto& [peer, segment] : j.items()) peers_[peer] = state_json::segment(segment);
}

double PeerTracker::known_until(const std::string& peer) const {
  auto it = peers_.find(peer);
  return it == peers_.end() ? 0.0 : it->second.t_end;
}

}  // namespace covernet::core
