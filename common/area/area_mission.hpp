#pragma once
// Turns an area scenario into its agents: which agents exist, with which
// role, and the configured behaviour object for each. `covernet sim` builds
// all of them in one process; each `covernet-<role>` process builds its own.

#include <memory>
#include <string>
#include <vector>

#include "area/area_scenario.hpp"
#include "area/ground_station_agent.hpp"
#include "area/report_plausibility.hpp"
#include "core/dtn/bundle_store.hpp"
#include "core/dtn/contact_model.hpp"
#include "core/mission/agent_spec.hpp"
#include "core/step/agent.hpp"

namespace covernet::core {

// A link that can carry bundles; they flow from `from` to `to`.
struct AreaLink {
  std::string kind;  // sn_gn, gn_gateway or gateway_ground
  std::string from;
  std::string to;
  LinkSpec spec;
};

class AreaMission {
 public:
  explicit AreaMission(AreaScenario scenario);

  const AreaScenario& scenario() const { return scenario_; }
  const ContactModel& contacts() const { return contacts_; }
  // Every agent, in a fixed order: SNs, GN, gateway, ground station.
  const std::vector<AgentSpec>& agents() const { return agents_; }
  // Every link, in a fixed order: each SN to its GN, each GN to the gateway,
  // the gateway to the ground station.
  const std::vector<AreaLink>& links() const { return links_; }
  // Throws std::invalid_argument for an id that is not in agents().
  // The ground station is made like any other agent but without a report
  // log; callers that persist reports build it from this config.
  std::unique_ptr<Agent> make_agent(const std::string& id, BundleStore& store) const;
  GroundStationConfig ground_station_config() const;
  // SN i's sensing points in visiting order.
  std::vector<Vec3> sn_plan(int i) const;
  // The scenario link between two agents (either order: sn_gn, gn_gateway,
  // gateway_ground), or null if they are not neighbours.
  const LinkSpec* link_between(const std::string& a, const std::string& b) const;
  // The agents `id` exchanges envelopes with: the other end of each of its links().
  std::vector<std::string> peers_of(const std::string& id) const;

 private:
  AreaScenario scenario_;
  ContactModel contacts_;
  std::vector<AgentSpec> agents_;
  std::vector<AreaLink> links_;
  // Every SN's plan, which the GNs, the gateway and the station check reports against.
  std::shared_ptr<const ReportPlausibility> plausibility_;
};

}  // namespace covernet::core
