#pragma once
// The ground station of a ropeway mission (docs/model.md#camera-coverage,
// docs/model.md#rope-placement): the destination of
// every camera's observation bundles. Takes each observation exactly once
// (custody, duplicates dropped by id), adds its segment to the exact per-point
// coverage, and records a row (t, H1..H5 over [0, t]) whenever one arrives. It
// also notes the cameras the clock declared dead and where each camera is
// (its telemetry), so that the loss shows and coverage can be reported before
// and after it. The dashboard reads all of it through state().

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/coverage/quota_coverage.hpp"
#include "core/dtn/contact_model.hpp"
#include "core/dtn/dtn_node.hpp"
#include "core/step/agent.hpp"
#include "core/step/agent_roles.hpp"
#include "core/step/outbox.hpp"

namespace covernet::core {

struct RopewayStationConfig {
  std::string id = kGroundStationId;
  std::vector<Vec3> points;
  std::vector<double> quotas;
  std::set<std::string> cameras;  // whose observations are accepted
  double horizon = 600.0;         // T
  LinkSpec gateway_link;
  AckTimeout ack_timeout{2};
};

// H1..H5 over [0, t] as known at the ground station at t.
struct CoverageRow {
  double t = 0.0;
  CoverageScores scores;
  std::uint64_t observations = 0;
};

struct CameraLoss {
  std::string camera;
  double t = 0.0;  // sim time at which the ground station learned of it
};

// What the ground station knows now, for the dashboard and the run's outputs.
struct RopewayState {
  double t = 0.0;
  std::vector<double> coverage;  // C_u over [0, min(t, T)] (all 0 at t = 0)
  const std::vector<double>* quotas = nullptr;
  std::map<std::string, Telemetry> cameras;  // latest motion of each camera
  std::vector<CameraLoss> lost;
  const std::vector<CoverageRow>* rows = nullptr;
  std::uint64_t observations = 0;
};

class RopewayStationAgent : public Agent {
 public:
  // Starts afresh: its coverage lives in memory, so a saved state is refused
  // (std::runtime_error) rather than resumed with coverage missing.
  RopewayStationAgent(RopewayStationConfig config, BundleStore& store, const ContactModel& contacts);

  const std::string& id() const override { return config_.id; }
  StepOutput step(const StepInput& input) override;
  std::optional<std::uint64_t> resumed_after() const override { return std::nullopt; }

  const QuotaCoverage& coverage() const { return coverage_; }
  const std::vector<CoverageRow>& rows() const { return rows_; }
  std::vector<CoverageRow> take_new_rows();
  const std::vector<CameraLoss>& lost() const { return lost_; }
  // For lost()[i]: the sim time of the first telemetry at or after its t in
  // which a surviving camera reports guarding (hovering under its re-planned
  // schedule), i.e. when the cameras' re-plan shows here; nullopt until then.
  std::optional<double> guarded_at(std::size_t i) const { return guarded_t_.at(i); }
  std::uint64_t observations() const { return observations_; }
  RopewayState state() const;

 private:
  bool valid(const Bundle& b) const;
  void note_guarding(const std::string& camera, double t);

  RopewayStationConfig config_;
  DtnNode dtn_;
  Outbox outbox_;
  QuotaCoverage coverage_;
  std::vector<CoverageRow> rows_;
  std::size_t rows_taken_ = 0;
  std::vector<CameraLoss> lost_;
  std::vector<std::optional<double>> guarded_t_;  // by lost_ index
  std::map<std::string, Telemetry> cameras_;
  std::uint64_t observations_ = 0;
  std::uint64_t rejected_ = 0;
  double now_ = 0.0;
};

}  // namespace covernet::core
