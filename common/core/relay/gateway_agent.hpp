#pragma once
// The gateway: the field's exit to the ground station. Takes custody of what
// the GNs deliver and relays it to the ground station at once.

#include <cstdint>
#include <optional>
#include <set>
#include <string>

#include "core/dtn/contact_model.hpp"
#include "core/dtn/dtn_node.hpp"
#include "core/step/agent.hpp"
#include "core/step/agent_roles.hpp"
#include "core/step/envelope_screen.hpp"
#include "core/step/outbox.hpp"

namespace covernet::core {

struct GatewayConfig {
  std::string id = kGatewayId;
  LinkSpec gn_link;  // GN -> gateway (range-less: outages and loss)
  std::string ground_station = kGroundStationId;
  LinkSpec ground_link;  // gateway -> ground station
  double dt = 0.5;
  AckTimeout ack_timeout{2};
  std::uint64_t contact_scan_steps = 4096;
  // Who may hand the gateway bundles (nullopt: anyone) and what it checks of
  // each before taking custody (unset: nothing); the mission knows both.
  std::optional<std::set<std::string>> field;
  DtnNode::BundleCheck bundle_check;
};

class GatewayAgent : public Agent {
 public:
  GatewayAgent(GatewayConfig config, BundleStore& store, const ContactModel& contacts);

  const std::string& id() const override { return config_.id; }
  StepOutput step(const StepInput& input) override;
  std::optional<std::uint64_t> resumed_after() const override { return resumed_after_; }

 private:
  GatewayConfig config_;
  DtnNode dtn_;
  Outbox outbox_;
  EnvelopeScreen screen_;
  std::optional<std::uint64_t> resumed_after_;
};

}  // namespace covernet::core
