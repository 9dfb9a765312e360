#include "scatter/scatter_scenario.hpp"

#include <cmath>

#include "core/step/agent_roles.hpp"  // kGroundStationId
#include "core/step/agent_roles.hpp"
#include "scatter/planner/lattice_rule.hpp"
#include "scatter/planner/scatter_gp.hpp"

namespace covernet::core {

std::string scatter_drone_id(int i) { return kScatterDroneRole + std::to_string(i); }

std::vector<std::string> ScatterScenario::agent_ids() const {
  std::vector<std::string> ids;
  for (int i = 0; i < drone_count(); ++i) ids.push_back(scatter_drone_id(i));
  ids.push_back(kGroundStationId);
  return ids;
}

std::uint64_t ScatterScenario::limit_step() const {
  return static_cast<std::uint64_t>(std::floor(time_limit / dt + 1e-9));
}

LandingModel ScatterScenario::landing_model(int drone) const {
  return {alpha_x, alpha_y, beta, homes.at(static_cast<std::size_t>(drone))};
}

namespace {

ScatterPoint read_point(const YamlReader& node) {
  const auto xy = node.as<std::vector<double>>(ValueRange::closed(-1e6, 1e6));
  if (xy.size() != 2) node.fail("must be a point [x, y], got " + std::to_string(xy.size()) + " numbers");
  return {xy[0], xy[1]};
}

}  // namespace

ScatterScenario load_scatter_scenario(YamlReader root) {
  ScatterScenario s;
  root.require_choice("kind", {"scatter"});
  s.name = root.optional<std::string>("name", "");
  s.description = root.optional<std::string>("description", "");
  s.seed = static_cast<std::uint64_t>(root.optional<long long>("seed", 1, ValueRange::closed(0, 9.0e15)));

  if (auto time = root.optional_child("time")) {
    s.dt = time->optional<double>("step", s.dt, ValueRange::closed(1e-3, 3600.0));
    s.time_limit = time->optional<double>("limit", s.time_limit, ValueRange::closed(0.0, 1e7));
  }

  if (auto grid = root.optional_child("grid")) {
    s.grid = grid->optional<int>("size", s.grid, ValueRange::closed(1, 30));
    s.spacing = grid->optional<double>("spacing", s.spacing, ValueRange::closed(1e-3, 1e4));
  }
  if (auto gp = root.optional_child("gp")) {
    s.kernel.gamma = gp->optional<double>("gamma", s.kernel.gamma, ValueRange::closed(1e-3, 1e4));
    s.kernel.floor = gp->optional<double>("epsilon", s.kernel.floor, ValueRange{0.0, true, 1.0, false});
  }
  if (auto landing = root.optional_child("landing")) {
    s.alpha_x = landing->optional<double>("alpha_x", s.alpha_x, ValueRange::closed(0.0, 100.0));
    s.alpha_y = landing->optional<double>("alpha_y", s.alpha_y, ValueRange::closed(0.0, 100.0));
    s.beta = landing->optional<double>("beta", s.beta, ValueRange::closed(0.0, 100.0));
  }

  const int candidates = s.grid * s.grid;
  if (auto planner = root.optional_child("planner")) {
    const std::string method = planner->optional_choice("method", {"smi", "mi", "random"}, "smi");
    s.method = method == "smi"  ? ScatterMethod::smi
               : method == "mi" ? ScatterMethod::mi
                                : ScatterMethod::random;
    s.sensors =
        planner->optional<int>("sensors", std::min(s.sensors, candidates), ValueRange::closed(1, candidates));
    // A scenario that names a Gauss-Hermite order and no lattice asks for Gauss-Hermite.
    const bool gauss_hermite = planner->has("quadrature_order") && !planner->has("lattice_points");
    s.quadrature_order =
        planner->optional<int>("quadrature_order", s.quadrature_order, ValueRange::closed(1, 16));
    s.lattice_points = planner->optional<int>("lattice_points", gauss_hermite ? 0 : s.lattice_points,
                                              ValueRange::closed(0, 10946));
    if (s.lattice_points != 0) {
      if (const auto problem = lattice_size_problem(s.lattice_points))
        planner->fail("lattice_points: " + *problem);
    }
    // [0, 1): 0 keeps SMI exact at any size (smi_local.hpp).
    s.smi_locality.tolerance = planner->optional<double>("smi_tolerance", s.smi_locality.tolerance,
                                                         ValueRange{0.0, true, 1.0, false});
    s.smi_locality.from_candidates = static_cast<std::size_t>(
        planner->optional<int>("smi_local_from", static_cast<int>(s.smi_locality.from_candidates),
                               ValueRange::closed(1, 100000000)));
  }
  if (s.sensors > candidates) s.sensors = candidates;  // the default on a grid smaller than 4 x 4

  const ScatterPoint y_init = default_scatter_start(s.grid, s.spacing);
  int count = 1;
  if (auto drones = root.optional_child("drones")) {
    count = drones->optional<int>("count", count, ValueRange::closed(1, 32));
    s.speed = drones->optional<double>("speed", s.speed, ValueRange::closed(0.01, 1000.0));
    if (auto homes = drones->optional_child("homes")) {
      const std::vector<YamlReader> items = homes->items();
      if (static_cast<int>(items.size()) != count) {
        homes->fail("needs one home per drone (count " + std::to_string(count) + "), got " +
                    std::to_string(items.size()));
      }
      for (const YamlReader& h : items) s.homes.push_back(read_point(h));
    }
  }
  if (s.homes.empty()) s.homes.assign(static_cast<std::size_t>(count), y_init);
  s.faults = read_faults(root, s.agent_ids(), s.time_limit);
  root.finish();

  // The floored kernel is not positive definite on every grid (docs/scatter.md).
  try {
    ScatterGp(s.candidates(), s.kernel).others_factor();
  } catch (const std::domain_error&) {
    throw ScenarioError("gp.epsilon", "gp.epsilon: the floored kernel is not positive definite on a " +
                                          std::to_string(s.grid) + " x " + std::to_string(s.grid) +
                                          " grid; use a smaller grid or epsilon 0");
  }
  return s;
}

ScatterScenario load_scatter_scenario_file(const std::string& path) {
  return load_scatter_scenario(YamlReader::load_file(path));
}

}  // namespace covernet::core
