#pragma once
// An area-sensing mission (docs/model.md#area-sensing): the square area and its MSCR grid, the
// SNs' policy, the GN's connection mode, the links and the DTN settings, as
// read from a scenario file. Loading validates every key.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "area/connection_mode.hpp"
#include "area/gn_partition.hpp"
#include "area/sensing_plan.hpp"
#include "core/dtn/ack_timeout.hpp"
#include "core/dtn/contact_model.hpp"
#include "core/mission/fault.hpp"
#include "core/scenario/yaml_reader.hpp"
#include "core/step/agent_roles.hpp"

namespace covernet::core {

struct AreaScenario {
  std::string name;
  std::string description;
  std::uint64_t seed = 1;

  double dt = 0.5;
  double time_limit = 100000.0;

  double side = 1024.0;
  int depth = 5;
  int split = 2;                      // sub-areas per edge, one SN each
  std::vector<double> level_weights;  // empty: uniform

  SensingPolicy policy = SensingPolicy::bfs;
  double sn_speed = 5.0;
  double sensing_time = 10.0;
  std::size_t batch = 5;

  ConnectionMode mode = ConnectionMode::full_fixed;
  double gn_speed = 5.0;
  // GNs, each serving its own contiguous run of sub-areas (area/gn_partition.hpp);
  // 1 is the paper's mission.
  int gn_count = 1;

  LinkSpec sn_gn;  // range defaults to the mode's
  LinkSpec gn_gateway;
  LinkSpec gateway_ground;

  double bundle_lifetime = 1e300;
  std::uint64_t ack_timeout_steps = 2;
  // Not a scenario key: a real-time agent process measures its links' round
  // trips (AckTimeout::wall_clock); sim and lockstep keep the fixed timeout.
  std::optional<MeasuredAckTimeout> measured_ack_timeout;
  AckTimeout ack_timeout() const {
    AckTimeout t(ack_timeout_steps);
    t.measured = measured_ack_timeout;
    return t;
  }

  std::vector<Fault> faults;  // injected by `covernet run`, ordered by time

  int sn_count() const { return split * split; }
  std::uint64_t limit_step() const;
  // Sub-area i's origin, in the GN's patrol order (boustrophedon over the split).
  Vec3 sub_area_origin(int i) const;
  double sub_area_side() const { return side / split; }
  int sub_area_blocks() const { return (1 << depth) / split; }
  // The GN that SN i reports to, and the SNs GN g serves (area/gn_partition.hpp).
  int gn_serving(int sn) const;
  SnRun sns_served_by(int gn) const;
  // The centre of the bounding box of GN g's sub-areas: where a hovering GN
  // waits; the area centre when there is one GN.
  Vec3 gn_part_centre(int gn) const;
  // Every agent id: SNs, GNs, gateway, ground station (AreaMission's order).
  std::vector<std::string> agent_ids() const;
};

// Throws ScenarioError naming the key for anything invalid or unknown.
AreaScenario load_area_scenario(YamlReader root);
AreaScenario load_area_scenario_file(const std::string& path);

// The agent ids of a mission, in a fixed order.
std::string sn_id(int i);
std::string gn_id(int g);
// The first GN (the only one with gn.count 1).
inline const std::string kGnId = "gn0";

}  // namespace covernet::core
