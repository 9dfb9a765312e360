#pragma once
// A sensing UAV (SN): flies its sensing plan, hovers to sense at each point,
// turns each result into a bundle for the ground station and hands bundles to
// a GN whenever one is in contact. In fixed-intermittent mode this is also
// where the SN decides to leave its plan and fly to the GN with a full batch.

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "area/connection_mode.hpp"
#include "area/peer_tracker.hpp"
#include "core/dtn/contact_model.hpp"
#include "core/dtn/dtn_node.hpp"
#include "core/step/agent.hpp"
#include "core/step/agent_roles.hpp"
#include "core/step/envelope_screen.hpp"
#include "core/step/outbox.hpp"
#include "core/step/step_clock.hpp"

namespace covernet::core {

// What an SN's telemetry says once its plan is done and every report is handed
// over; its GNs then stop sending it their segments.
inline const std::string kSnDoneActivity = "done";

struct SensingUavConfig {
  std::string id;
  std::vector<Vec3> plan;  // sensing points in visiting order; the SN starts at the first
  double speed = 5.0;
  double sensing_time = 10.0;
  ConnectionMode mode = ConnectionMode::full_fixed;
  std::size_t batch = 5;
  std::vector<std::string> gns;  // GN ids, tried in this order
  LinkSpec link;                 // the SN-GN link (range from the mode)
  double dt = 0.5;
  std::string destination = kGroundStationId;
  double bundle_lifetime = 1e300;
  AckTimeout ack_timeout{2};
  std::uint64_t contact_scan_steps = 4096;  // how far ahead to look for a contact
};

class SensingUavAgent : public Agent {
 public:
  SensingUavAgent(SensingUavConfig config, BundleStore& store, const ContactModel& contacts);

  const std::string& id() const override { return config_.id; }
  StepOutput step(const StepInput& input) override;
  std::optional<std::uint64_t> resumed_after() const override { return resumed_after_; }

  Vec3 position_at(double t) const { return current_.segment.position_at(t); }
  bool plan_done() const { return plan_done_; }
  // Plan done and every report handed over: nothing left for this SN to do.
  bool finished() const { return plan_done_ && dtn_.held() == 0; }

 private:
  enum class Purpose { sense, to_plan_point, to_gn, back_from_gn, park, idle };
  struct Activity {
    Purpose purpose = Purpose::idle;
    MotionSegment segment;
  };

  void advance_to(double t);
  void finish_activity();
  void start_hover(Purpose purpose, double t, Vec3 at, double duration);
  void start_flight(Purpose purpose, double t, Vec3 from, Vec3 to);
  void head_for_plan_point(std::size_t index, double t, Vec3 from);
  void create_report(double t, Vec3 at);
  // Where to wait for a transfer: 0.9 x range from the GN, on the line towards `from`.
  std::optional<Vec3> approach_point(double t, Vec3 from) const;
  std::optional<std::string> gn_in_contact(double t) const;
  std::uint64_t next_event(std::uint64_t step) const;
  const char* activity_name() const;
  std::string saved_state(std::uint64_t step) const;
  void restore(const std::string& state);

  SensingUavConfig config_;
  const ContactModel& contacts_;
  DtnNode dtn_;
  PeerTracker peers_;
  EnvelopeScreen screen_;  // only its GNs talk to an SN
  StepClock clock_;
  Outbox outbox_;
  Activity current_;
  std::size_t plan_index_ = 0;  // the plan point being sensed or flown to
  Vec3 return_point_;
  bool plan_done_ = false;
  std::uint64_t next_report_seq_ = 0;
  std::uint64_t generated_ = 0;
  bool telemetry_dirty_ = true;
  bool announced_done_ = false;  // the latest telemetry said kSnDoneActivity
  std::optional<std::uint64_t> resumed_after_;
};

}  // namespace covernet::core
