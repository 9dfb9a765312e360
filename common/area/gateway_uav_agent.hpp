#pragma once
// A gateway UAV (GN): hovers at the area centre or patrols the SN sub-area
// centres, takes custody of SN bundles while in range and relays them to the
// gateway at once.

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "area/connection_mode.hpp"
#include "area/peer_tracker.hpp"
#include "area/report_plausibility.hpp"
#include "core/dtn/contact_model.hpp"
#include "core/dtn/dtn_node.hpp"
#include "core/step/agent.hpp"
#include "core/step/agent_roles.hpp"
#include "core/step/envelope_screen.hpp"
#include "core/step/outbox.hpp"
#include "core/step/step_clock.hpp"

namespace covernet::core {

struct GatewayUavConfig {
  std::string id;
  // One point: hover there. Several: patrol them cyclically without dwelling,
  // starting at the first at t = 0.
  std::vector<Vec3> route;
  double speed = 5.0;
  std::vector<std::string> sns;
  LinkSpec sn_link;
  std::string gateway = kGatewayId;
  LinkSpec gateway_link;
  double dt = 0.5;
  AckTimeout ack_timeout{2};
  std::uint64_t contact_scan_steps = 4096;
  // The SNs' plans: a bundle must be what its SN can have made (null: not checked).
  std::shared_ptr<const ReportPlausibility> plausibility;
};

class GatewayUavAgent : public Agent {
 public:
  GatewayUavAgent(GatewayUavConfig config, BundleStore& store, const ContactModel& contacts);

  const std::string& id() const override { return config_.id; }
  StepOutput step(const StepInput& input) override;
  std::optional<std::uint64_t> resumed_after() const override { return resumed_after_; }
  Vec3 position_at(double t) const { return leg_.position_at(t); }

 private:
  void advance_to(double t);
  void start_leg(double t);
  std::optional<LinkSpec> sn_link_if_up(const std::string& sn, double t) const;

  GatewayUavConfig config_;
  DtnNode dtn_;
  PeerTracker peers_;
  EnvelopeScreen screen_;
  StepClock clock_;
  Outbox outbox_;
  MotionSegment leg_;
  std::size_t leg_index_ = 0;  // leg from route[i] to route[i+1 mod n]
  bool telemetry_dirty_ = true;
  // SNs whose telemetry said kSnDoneActivity: they need no more segments, and
  // a patrol's telemetry to them alone would keep the mission from ending.
  std::set<std::string> done_sns_;
  std::optional<std::uint64_t> resumed_after_;
};

}  // namespace covernet::core
