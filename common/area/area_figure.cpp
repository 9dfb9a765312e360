#include "area/area_figure.hpp"

#include "core/scenario/scenario_error.hpp"

namespace covernet::core {

const std::vector<ConnectionMode>& area_figure_modes() {
  static const std::vector<ConnectionMode> modes = {
      ConnectionMode::full_fixed, ConnectionMode::mobile_intermittent, ConnectionMode::fixed_intermittent};
  return modes;
}

const std::vector<SensingPolicy>& area_figure_policies() {
  static const std::vector<SensingPolicy> policies = {SensingPolicy::xy_sweep, SensingPolicy::eddy_sweep,
                                                      SensingPolicy::bfs};
  return policies;
}

std::vector<AreaFigureCase> area_figure_cases() {
  std::vector<AreaFigureCase> cases;
  for (ConnectionMode mode : area_figure_modes()) {
    for (SensingPolicy policy : area_figure_policies()) cases.push_back({mode, policy});
  }
  return cases;
}

std::string short_name(ConnectionMode mode) {
  switch (mode) {
    case ConnectionMode::full_fixed:
      return "full";
    case ConnectionMode::mobile_intermittent:
      return "mobile";
    case ConnectionMode::fixed_intermittent:
      return "fixed";
  }
  return "?";
}

std::string short_name(SensingPolicy policy) {
  switch (policy) {
    case SensingPolicy::xy_sweep:
      return "xy";
    case SensingPolicy::eddy_sweep:
      return "eddy";
    case SensingPolicy::bfs:
      return "bfs";
  }
  return "?";
}

std::string area_figure_name(const AreaFigureCase& c) {
  return "area-" + short_name(c.policy) + "-" + short_name(c.mode);
}

std::string display_name(ConnectionMode mode) {
  switch (mode) {
    case ConnectionMode::full_fixed:
      return "full-connected fixed GN";
    case ConnectionMode::mobile_intermittent:
      return "intermittent mobile GN";
    case ConnectionMode::fixed_intermittent:
      return "intermittent fixed GN";
  }
  return "?";
}

std::string display_name(SensingPolicy policy) {
  switch (policy) {
    case SensingPolicy::xy_sweep:
      return "XY-sweep";
    case SensingPolicy::eddy_sweep:
      return "Eddy-sweep";
    case SensingPolicy::bfs:
      return "BFS";
  }
  return "?";
}

std::vector<AreaFigureScenario> load_area_figure_scenarios(const std::filesystem::path& dir) {
  std::vector<AreaFigureScenario> out;
  for (const AreaFigureCase& c : area_figure_cases()) {
    const std::filesystem::path file = dir / (area_figure_name(c) + ".yaml");
    AreaScenario scenario;
    try {
      scenario = load_area_scenario_file(file.string());
    } catch (const ScenarioError& e) {
      throw AreaFigureError(e.located(file.string()));
    }
    if (scenario.policy != c.policy || scenario.mode != c.mode) {
      throw AreaFigureError(file.string() + ": expected sn.policy " + std::string(to_string(c.policy)) +
                            " and gn.mode " + std::string(to_string(c.mode)) + ", got " +
                            std::string(to_string(scenario.policy)) + " and " +
                            std::string(to_string(scenario.mode)));
    }
    if (scenario.name.empty()) scenario.name = area_figure_name(c);
    out.push_back({c, file, std::move(scenario)});
  }
  return out;
}

std::vector<AreaFigureRun> run_area_figure(const std::vector<AreaFigureScenario>& scenarios,
                                           const std::function<void(const AreaFigureRun&)>& on_done) {
  std::vector<AreaFigureRun> runs;
  for (const AreaFigureScenario& s : scenarios) {
    SimulationOptions options;  // store_dir unset: in-memory stores
    runs.push_back({s.which, area_figure_name(s.which), simulate_area(s.scenario, options)});
    if (on_done) on_done(runs.back());
  }
  return runs;
}

const AreaFigureRun& find_run(const std::vector<AreaFigureRun>& runs, ConnectionMode mode,
                              SensingPolicy policy) {
  for (const AreaFigureRun& run : runs) {
    if (run.which.mode == mode && run.which.policy == policy) return run;
  }
  throw std::out_of_range("no area run for " + area_figure_name({mode, policy}));
}

}  // namespace covernet::core
