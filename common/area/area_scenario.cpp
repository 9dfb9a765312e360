#include "area/area_scenario.hpp"
#include "core/mission/link_spec_reader.hpp"
#include "core/step/agent_roles.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace covernet::core {

std::string sn_id(int i) { return kSnRole + std::to_string(i); }
std::string gn_id(int g) { return kGnRole + std::to_string(g); }

std::uint64_t AreaScenario::limit_step() const {
  return static_cast<std::uint64_t>(std::floor(time_limit / dt + 1e-9));
}

std::vector<std::string> AreaScenario::agent_ids() const {
  std::vector<std::string> ids;
  for (int i = 0; i < sn_count(); ++i) ids.push_back(sn_id(i));
  for (int g = 0; g < gn_count; ++g) ids.push_back(gn_id(g));
  ids.insert(ids.end(), {kGatewayId, kGroundStationId});
  return ids;
}

namespace {

struct Cell {
  int col = 0;
  int row = 0;
};

// Sub-area i's column and row: boustrophedon over the split.
Cell sub_area_cell(int i, int split) {
  const int row = i / split;
  const int col_in_row = i % split;
  return Cell{row % 2 == 0 ? col_in_row : split - 1 - col_in_row, row};
}

}  // namespace

Vec3 AreaScenario::sub_area_origin(int i) const {
  const Cell c = sub_area_cell(i, split);
  const double w = sub_area_side();
  return Vec3{c.col * w, c.row * w, 0.0};
}

int AreaScenario::gn_serving(int sn) const { return core::gn_serving(sn, sn_count(), gn_count); }

SnRun AreaScenario::sns_served_by(int gn) const { return core::sns_served_by(gn, sn_count(), gn_count); }

Vec3 AreaScenario::gn_part_centre(int gn) const {
  // In sub-area units, so that one GN's box (0 .. split) gives exactly side / 2.
  const SnRun run = sns_served_by(gn);
  int col_min = split, col_max = 0, row_min = split, row_max = 0;
  for (int i = run.first; i < run.end; ++i) {
    const Cell c = sub_area_cell(i, split);
    col_min = std::min(col_min, c.col);
    col_max = std::max(col_max, c.col + 1);
    row_min = std::min(row_min, c.row);
    row_max = std::max(row_max, c.row + 1);
  }
  const double to_metres = side / (2.0 * split);
  return Vec3{(col_min + col_max) * to_metres, (row_min + row_max) * to_metres, 0.0};
}

namespace {

bool is_power_of_two(int v) { return v > 0 && (v & (v - 1)) == 0; }

}  // namespace

AreaScenario load_area_scenario(YamlReader root) {
  AreaScenario s;
  root.optional_choice("kind", {"area"}, "area");
  s.name = root.optional<std::string>("name", "");
  s.description = root.optional<std::string>("description", "");
  s.seed = static_cast<std::uint64_t>(root.optional<long long>("seed", 1, ValueRange::closed(0, 9.0e15)));

  if (auto time = root.optional_child("time")) {
    s.dt = time->optional<double>("step", s.dt, ValueRange::closed(1e-3, 3600.0));
    s.time_limit = time->optional<double>("limit", s.time_limit, ValueRange::closed(0.0, 1e7));
  }

  YamlReader area = root.child("area");
  s.side = area.require<double>("side", ValueRange::closed(1.0, 1e7));
  s.depth = area.optional<int>("depth", s.depth, ValueRange::closed(1, 12));
  s.split = area.optional<int>("split", s.split, ValueRange::closed(1, 16));
  if (!is_power_of_two(s.split) || s.split > (1 << s.depth)) {
    area.child("split").fail("must be a power of two no larger than 2^depth = " +
                             std::to_string(1 << s.depth) + ", got " + std::to_string(s.split));
  }
  if (auto weights = area.optional_child("level_weights")) {
    s.level_weights = weights->as<std::vector<double>>(ValueRange::non_negative());
    if (s.level_weights.size() != static_cast<std::size_t>(s.depth)) {
      weights->fail("needs one weight per level (" + std::to_string(s.depth) + "), got " +
                    std::to_string(s.level_weights.size()));
    }
    const double sum = std::accumulate(s.level_weights.begin(), s.level_weights.end(), 0.0);
    if (std::abs(sum - 1.0) > 1e-9) weights->fail("must sum to 1, got " + format_number(sum));
  }

  YamlReader sn = root.child("sn");
  s.policy = parse_sensing_policy(sn.require_choice("policy", {"xy_sweep", "eddy_sweep", "bfs"}));
  s.sn_speed = sn.optional<double>("speed", s.sn_speed, ValueRange::closed(0.01, 1000.0));
  s.sensing_time = sn.optional<double>("sensing_time", s.sensing_time, ValueRange::closed(0.0, 1e5));
  s.batch = static_cast<std::size_t>(sn.optional<int>("batch", 5, ValueRange::closed(1, 100000)));

  YamlReader gn = root.child("gn");
  s.mode = parse_connection_mode(
      gn.require_choice("mode", {"full_fixed", "mobile_intermittent", "fixed_intermittent"}));
  s.gn_speed = gn.optional<double>("speed", s.gn_speed, ValueRange::closed(0.01, 1000.0));
  s.sn_gn.range = gn.optional<double>("range", default_range(s.mode), ValueRange::positive());
  s.gn_count = gn.optional<int>("count", s.gn_count, ValueRange::closed(1, 4096));
  if (s.gn_count > s.sn_count()) {
    gn.child("count").fail(
        "must be no larger than the number of SNs (area.split² = " + std::to_string(s.sn_count()) +
        "): each GN serves at least one SN, got " + std::to_string(s.gn_count));
  }

  if (auto links = root.optional_child("links")) {
    const double range = s.sn_gn.range;
    s.sn_gn = read_link_spec(*links, "sn_gn", false);
    s.sn_gn.range = range;
    s.gn_gateway = read_link_spec(*links, "gn_gateway", false);
    s.gateway_ground = read_link_spec(*links, "gateway_ground", false);
  }

  if (auto dtn = root.optional_child("dtn")) {
    s.bundle_lifetime = dtn->optional<double>("lifetime", s.bundle_lifetime, ValueRange::positive());
    s.ack_timeout_steps =
        static_cast<std::uint64_t>(dtn->optional<int>("ack_timeout_steps", 2, ValueRange::closed(2, 100000)));
  }
  s.faults = read_faults(root, s.agent_ids(), s.time_limit);
  root.finish();
  return s;
}

AreaScenario load_area_scenario_file(const std::string& path) {
  return load_area_scenario(YamlReader::load_file(path));
}

}  // namespace covernet::core
