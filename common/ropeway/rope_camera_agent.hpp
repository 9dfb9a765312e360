#pragma once
// A rope camera (docs/model.md#rope-placement): moves along its rope under its RopeSchedule and
// turns every finished leg (a travel or a hover, cut at the horizon) into an
// observation bundle for the ground station, handed to the gateway under
// custody (retransmitted until acknowledged). Its motion also goes to the
// ground station as telemetry when a leg starts, for the dashboard.
//
// Failure recovery: when the clock says a camera died (AgentLost), a camera
// whose rope shares a merged point with the dead camera's rope dwells at that
// merged point for `recovery_dwell` on every visit, so the point's members
// stay covered. Its next event is the end of the current leg.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "core/dtn/contact_model.hpp"
#include "core/dtn/dtn_node.hpp"
#include "core/step/agent.hpp"
#include "core/step/agent_roles.hpp"
#include "core/step/outbox.hpp"
#include "ropeway/planner/rope_schedule.hpp"

namespace covernet::core {

// The telemetry activity of a camera hovering while it guards a point a dead
// camera left (the ground station times the re-plan after a loss by it).
inline constexpr const char* kRopeCameraGuarding = "guard";

struct RopeCameraConfig {
  std::string id;
  std::array<std::size_t, 2> merged{0, 0};  // the merged points at the rope's ends
  std::array<Vec3, 2> ends;
  double speed = 1.0;
  double range = 10.0;                    // r_d
  std::array<double, 2> dwell{0.0, 0.0};  // hover at each end on arrival, s
  double recovery_dwell = 0.0;            // at a merged point a dead camera left, s
  // Every camera's rope ends (merged-point ids), to know what a loss orphans.
  std::map<std::string, std::array<std::size_t, 2>> ropes;
  std::string gateway = kGatewayId;
  std::string ground_station = kGroundStationId;
  LinkSpec link;  // camera -> gateway (range-less: outages and loss)
  double dt = 0.5;
  double horizon = 600.0;
  AckTimeout ack_timeout{2};
  std::uint64_t contact_scan_steps = 4096;
};

class RopeCameraAgent : public Agent {
 public:
  RopeCameraAgent(RopeCameraConfig config, BundleStore& store, const ContactModel& contacts);

  const std::string& id() const override { return config_.id; }
  StepOutput step(const StepInput& input) override;
  std::optional<std::uint64_t> resumed_after() const override { return resumed_after_; }

  const RopeLeg& leg() const { return leg_; }
  const RopeSchedule& schedule() const { return schedule_; }
  // Merged points whose other camera died and that this camera now guards.
  const std::set<std::size_t>& guarding() const { return guarding_; }
  std::uint64_t observations() const { return next_seq_; }

 private:
  void observe(const MotionSegment& segment, double t);
  void advance_to(double t);
  void on_loss(const std::string& camera, double t);
  std::uint64_t next_event(std::uint64_t step) const;
  std::string saved_state(std::uint64_t step) const;
  void restore(const std::string& state);

  RopeCameraConfig config_;
  DtnNode dtn_;
  Outbox outbox_;
  RopeSchedule schedule_;
  RopeLeg leg_;
  bool closed_ = false;  // the horizon's cut leg has been observed
  bool telemetry_dirty_ = true;
  std::set<std::size_t> guarding_;
  std::uint64_t next_seq_ = 0;
  std::uint64_t rejected_ = 0;
  std::optional<std::uint64_t> resumed_after_;
};

}  // namespace covernet::core
