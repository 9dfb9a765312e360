#pragma once
// What the dashboard page shows, folded from the event stream: the mission
// description, each agent's current motion segment and recent track, its
// counters, the MSCR now and its history, the finest blocks sensed (with
// when), the links' up/down state and measured figures (with a short history); for a scatter mission its
// recorded drops; for a ropeway mission H1..H5 now and their history, the points' C_u and the cameras lost.
// snapshot() is what a (re)connecting page starts from; the page's script applies later events with the same
// rules (common/web/assets/dashboard.js, applyEvent).

#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "core/dashboard/dashboard_event.hpp"

namespace covernet::core {

class DashboardState {
 public:
  // Positions kept per agent for its drawn track.
  static constexpr std::size_t kTrackPoints = 200;
  // Points kept per link for its loss and delay chart ([t, packet_loss, delay_p50, delay_p95]).
  static constexpr std::size_t kLinkHistoryPoints = 300;

  explicit DashboardState(std::string mode = "live");

  void apply(const DashboardEvent& event);
  // {"mode","seq","t","finished","mission","agents","counters","mscr",
  //  "mscr_history","blocks","links","link_quality","link_quality_history",
  //  "drops","coverage","coverage_history",
  //  "point_coverage","lost","latest"}; see docs/dashboard.md.
  const nlohmann::json& snapshot() const { return state_; }
  std::uint64_t seq() const { return state_["seq"].get<std::uint64_t>(); }

 private:
  nlohmann::json state_;
};

}  // namespace covernet::core
