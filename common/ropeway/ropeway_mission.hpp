#pragma once
// Turns a ropeway scenario into its agents: one rope camera per rope (cam0,
// cam1, ... in rope order), the gateway and the ground station computing
// coverage. `covernet sim` builds all of them in one process; each process
// builds its own.

#include <memory>
#include <string>
#include <vector>

#include "core/dtn/bundle_store.hpp"
#include "core/dtn/contact_model.hpp"
#include "core/mission/agent_spec.hpp"
#include "core/relay/gateway_agent.hpp"
#include "core/step/agent.hpp"
#include "ropeway/rope_camera_agent.hpp"
#include "ropeway/ropeway_scenario.hpp"
#include "ropeway/ropeway_station_agent.hpp"

namespace covernet::core {

class RopewayMission {
 public:
  explicit RopewayMission(RopewayScenario scenario);

  const RopewayScenario& scenario() const { return scenario_; }
  const ContactModel& contacts() const { return contacts_; }
  // Every agent, in a fixed order: the cameras, the gateway, the ground station.
  const std::vector<AgentSpec>& agents() const { return agents_; }
  RopeCameraConfig camera_config(std::size_t rope) const;
  GatewayConfig gateway_config() const;
  RopewayStationConfig station_config() const;
  // Throws std::invalid_argument for an id that is not in agents().
  std::unique_ptr<Agent> make_agent(const std::string& id, BundleStore& store) const;

 private:
  RopewayScenario scenario_;
  ContactModel contacts_;
  std::vector<AgentSpec> agents_;
};

}  // namespace covernet::core
