#pragma once
// What an agent knows of its peers' motion: the latest telemetry segment of
// each, from which a position at any covered instant follows.

#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/step/messages.hpp"

namespace covernet::core {

class PeerTracker {
 public:
  void update(const std::string& peer, const Telemetry& telemetry);
  bool knows(const std::string& peer) const { return peers_.count(peer) != 0; }
  // Position at t from the latest segment; a peer never heard of has none.
  std::optional<Vec3> position_at(const std::string& peer, double t) const;
  // Until when the peer's current segment is known to hold.
  double known_until(const std::string& peer) const;

  // For the agent's saved state: a restarted agent must still know where its
  // peers are (a hovering GN never sends another segment).
  nlohmann::json to_json() const;
  void restore(const nlohmann::json& j);

 private:
  std::map<std::string, MotionSegment> peers_;
};

}  // namespace covernet::core
