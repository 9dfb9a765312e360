#pragma once
// A ropeway mission (docs/model.md#rope-placement, issue 4): monitoring points from a map,
// the rope plan (planned here with the proposed or k-means method, or read
// from a plan.json), one camera per rope moving under a schedule (patrol, or
// dwell: longer at the end whose merged point has the higher quota), the
// points' quotas, the horizon T, the links and the faults, as read from a
// scenario file with `kind: ropeway`. Loading validates every key and checks
// the plan with the independent plan checker.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/dtn/ack_timeout.hpp"
#include "core/dtn/contact_model.hpp"
#include "core/mission/fault.hpp"
#include "core/scenario/yaml_reader.hpp"
#include "ropeway/planner/rope_parameters.hpp"
#include "ropeway/planner/rope_plan.hpp"

namespace covernet::core {

enum class RopeScheduleKind { patrol, dwell };

struct RopewayScenario {
  std::string name;
  std::string description;
  std::uint64_t seed = 1;

  std::string map;        // the monitoring points' CSV, as written (resolved against the scenario's folder)
  std::string plan_file;  // "" : planned with `method`
  std::string method = "proposed";
  RopeParameters params;
  std::vector<Vec3> points;
  std::vector<double> quotas;  // α_u, one per point
  RopePlan plan;

  double speed = 1.0;  // m/s along the rope
  RopeScheduleKind schedule = RopeScheduleKind::patrol;
  double dwell = 10.0;           // dwell schedule: s at the end with the higher quota
  double recovery_dwell = 20.0;  // s at a merged point a dead camera left

  double dt = 0.5;
  double horizon = 600.0;   // T
  double time_limit = 0.0;  // horizon + a drain allowance unless set

  LinkSpec camera_gateway;
  LinkSpec gateway_ground;
  std::uint64_t ack_timeout_steps = 2;
  // Not a scenario key: a real-time agent process measures its links' round
  // trips (AckTimeout::wall_clock); sim and lockstep keep the fixed timeout.
  std::optional<MeasuredAckTimeout> measured_ack_timeout;
  AckTimeout ack_timeout() const {
    AckTimeout t(ack_timeout_steps);
    t.measured = measured_ack_timeout;
    return t;
  }

  std::vector<Fault> faults;  // a camera may be killed for good (no restart_after)

  std::uint64_t limit_step() const;
  std::size_t camera_count() const { return plan.ropes.size(); }
  // Every agent id: the cameras (cam0.. by rope), the gateway, the ground station.
  std::vector<std::string> agent_ids() const;
  // A merged point's quota: the highest of its members' (0 for an empty one).
  double merged_quota(std::size_t v) const;
};

// `base` is the folder relative paths (map, plan file) are resolved against.
// Throws ScenarioError naming the key for anything invalid or unknown.
RopewayScenario load_ropeway_scenario(YamlReader root, const std::filesystem::path& base);
RopewayScenario load_ropeway_scenario_file(const std::string& path);

std::string rope_camera_id(std::size_t rope);

}  // namespace covernet::core
