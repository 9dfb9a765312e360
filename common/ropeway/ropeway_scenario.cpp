#include "ropeway/ropeway_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "core/mission/link_spec_reader.hpp"
#include "core/scenario/file_readability.hpp"
#include "core/step/agent_roles.hpp"
#include "ropeway/planner/monitoring_points_csv.hpp"
#include "ropeway/planner/plan_checker.hpp"
#include "ropeway/planner/plan_json.hpp"

namespace covernet::core {

std::string rope_camera_id(std::size_t rope) { return "cam" + std::to_string(rope); }

std::uint64_t RopewayScenario::limit_step() const {
  return static_cast<std::uint64_t>(std::floor(time_limit / dt + 1e-9));
}

std::vector<std::string> RopewayScenario::agent_ids() const {
  std::vector<std::string> ids;
  for (std::size_t e = 0; e < camera_count(); ++e) ids.push_back(rope_camera_id(e));
  ids.push_back(kGatewayId);
  ids.push_back(kGroundStationId);
  return ids;
}

double RopewayScenario::merged_quota(std::size_t v) const {
  double q = 0.0;
  for (std::size_t u : plan.merged_points.at(v).members) q = std::max(q, quotas.at(u));
  return q;
}

namespace {

std::filesystem::path resolve(const std::filesystem::path& base, const std::string& file) {
  const std::filesystem::path p(file);
  return p.is_absolute() ? p : base / p;
}

void read_plan(RopewayScenario& s, YamlReader plan, const std::filesystem::path& base) {
  YamlReader map = plan.child("map");
  s.map = map.as<std::string>();
  try {
    s.points = read_monitoring_points(resolve(base, s.map));
  } catch (const std::exception& e) {
    map.fail(std::string("cannot read the monitoring points: ") + e.what());
  }
  if (s.points.empty()) map.fail("the map has no monitoring points");

  if (auto file = plan.optional_child("file")) {
    s.plan_file = file->as<std::string>();
    for (const char* key : {"method", "rd", "lmax", "theta_deg", "q"}) {
      if (plan.has(key)) plan.child(key).fail("comes from the plan file; remove it (or plan.file)");
    }
    try {
      const auto plan_path = resolve(base, s.plan_file);
      require_readable_file(plan_path);
      std::ifstream in(plan_path);
      if (!in) throw std::invalid_argument("cannot read " + plan_path.string());
      const LoadedPlan loaded = plan_from_json(nlohmann::json::parse(in));
      s.method = loaded.method;
      s.params = loaded.params;
      s.plan = loaded.plan;
    } catch (const std::exception& e) {
      file->fail(std::string("cannot load the plan: ") + e.what());
    }
  } else {
    s.method = plan.optional_choice("method", {"proposed", "kmeans"}, "proposed");
    s.params.rd = plan.optional<double>("rd", s.params.rd, ValueRange::closed(0.01, 1e4));
    s.params.lmax = plan.optional<double>("lmax", s.params.lmax, ValueRange::closed(0.01, 1e4));
    s.params.theta = plan.optional<double>("theta_deg", 90.0, ValueRange{0.0, false, 180.0, true}) *
                     std::numbers::pi / 180.0;
    s.params.q = plan.optional<double>("q", s.params.q, ValueRange::unit());
    s.plan = make_plan_report(s.method, s.points, s.params, 1).plan;
  }
  const std::vector<std::string> violations = check_plan(s.points, s.params, s.plan);
  if (!violations.empty()) {
    plan.fail("the rope plan breaks " + std::to_string(violations.size()) +
              " constraint(s), first: " + violations.front());
  }
  if (s.plan.ropes.empty()) plan.fail("the rope plan has no ropes (no camera to run)");
  for (const Rope& r : s.plan.ropes) {
    if (!(rope_length(s.plan, r) > 0.0)) plan.fail("the rope plan has a rope of zero length");
  }
}

}  // namespace

RopewayScenario load_ropeway_scenario(YamlReader root, const std::filesystem::path& base) {
  RopewayScenario s;
  root.require_choice("kind", {"ropeway"});
  s.name = root.optional<std::string>("name", "");
  s.description = root.optional<std::string>("description", "");
  s.seed = static_cast<std::uint64_t>(root.optional<long long>("seed", 1, ValueRange::closed(0, 9.0e15)));

  read_plan(s, root.child("plan"), base);

  s.quotas.assign(s.points.size(), 0.5);
  if (auto coverage = root.optional_child("coverage")) {
    const double quota = coverage->optional<double>("quota", 0.5, ValueRange::unit());
    s.quotas.assign(s.points.size(), quota);
    if (auto quotas = coverage->optional_child("quotas")) {
      s.quotas = quotas->as<std::vector<double>>(ValueRange::unit());
      if (s.quotas.size() != s.points.size()) {
        quotas->fail("needs one quota per monitoring point (" + std::to_string(s.points.size()) + "), got " +
                     std::to_string(s.quotas.size()));
      }
      if (coverage->has("quota")) coverage->child("quota").fail("give either quota or quotas, not both");
    }
  }

  if (auto cameras = root.optional_child("cameras")) {
    s.speed = cameras->optional<double>("speed", s.speed, ValueRange::closed(0.01, 100.0));
    s.schedule = cameras->optional_choice("schedule", {"patrol", "dwell"}, "patrol") == "dwell"
                     ? RopeScheduleKind::dwell
                     : RopeScheduleKind::patrol;
    s.dwell = cameras->optional<double>("dwell", s.dwell, ValueRange::closed(0.0, 1e5));
    s.recovery_dwell =
        cameras->optional<double>("recovery_dwell", s.recovery_dwell, ValueRange::closed(0.0, 1e5));
  }

  if (auto time = root.optional_child("time")) {
    s.dt = time->optional<double>("step", s.dt, ValueRange::closed(1e-3, 3600.0));
    s.horizon = time->optional<double>("horizon", s.horizon, ValueRange::closed(1.0, 1e7));
    s.time_limit = s.horizon + 60.0;
    s.time_limit = time->optional<double>("limit", s.time_limit, ValueRange::closed(s.horizon, 1e7));
  } else {
    s.time_limit = s.horizon + 60.0;
  }

  if (auto links = root.optional_child("links")) {
    s.camera_gateway = read_link_spec(*links, "camera_gateway", false);
    s.gateway_ground = read_link_spec(*links, "gateway_ground", false);
  }
  if (auto dtn = root.optional_child("dtn")) {
    s.ack_timeout_steps =
        static_cast<std::uint64_t>(dtn->optional<int>("ack_timeout_steps", 2, ValueRange::closed(2, 100000)));
  }

  const std::vector<std::string> ids = s.agent_ids();
  const std::vector<std::string> cameras(ids.begin(),
                                         ids.begin() + static_cast<std::ptrdiff_t>(s.camera_count()));
  s.faults = read_faults(root, ids, s.time_limit, cameras);
  std::vector<YamlReader> fault_nodes = root.optional_list("faults");
  for (std::size_t i = 0; i < s.faults.size(); ++i) {
    if (s.faults[i].target == kGroundStationId && s.faults[i].action == FaultAction::kill) {
      // The station's coverage lives in memory (docs/ropeway.md).
      throw ScenarioError("faults",
                          "faults: a ropeway ground station cannot be killed (its coverage is not "
                          "restored from its store); kill a camera or the gateway");
    }
  }
  std::size_t permanent = 0;
  for (const Fault& f : s.faults) permanent += f.permanent() ? 1 : 0;
  if (permanent > 0 && permanent == s.camera_count()) {
    throw ScenarioError("faults", "faults: at least one camera must stay alive");
  }
  root.finish();
  return s;
}

RopewayScenario load_ropeway_scenario_file(const std::string& path) {
  return load_ropeway_scenario(YamlReader::load_file(path), std::filesystem::path(path).parent_path());
}

}  // namespace covernet::core
