#pragma once
// The paper's nine area missions (Figs. 9–11): three SN policies under three
// connection modes, read from the shipped area-<policy>-<mode>.yaml files and
// run in process with in-memory stores.

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "area/area_scenario.hpp"
#include "area/area_simulation.hpp"
#include "area/connection_mode.hpp"
#include "area/sensing_plan.hpp"

namespace covernet::core {

struct AreaFigureCase {
  ConnectionMode mode = ConnectionMode::full_fixed;
  SensingPolicy policy = SensingPolicy::xy_sweep;
};

// Modes full, mobile, fixed; policies XY, Eddy, BFS; in that order.
const std::vector<ConnectionMode>& area_figure_modes();
const std::vector<SensingPolicy>& area_figure_policies();
// The nine cases, mode-major in the orders above.
std::vector<AreaFigureCase> area_figure_cases();

// "full", "mobile", "fixed" and "xy", "eddy", "bfs": the file-name parts.
std::string short_name(ConnectionMode mode);
std::string short_name(SensingPolicy policy);
// "area-xy-full": the scenario file's stem and the run folder's name.
std::string area_figure_name(const AreaFigureCase& c);
// "full-connected fixed GN", "intermittent mobile GN", "intermittent fixed GN".
std::string display_name(ConnectionMode mode);
// "XY-sweep", "Eddy-sweep", "BFS".
std::string display_name(SensingPolicy policy);

// A scenario file of the nine that is missing, invalid, or describes another
// case than its name says; what() names the file.
class AreaFigureError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct AreaFigureScenario {
  AreaFigureCase which;
  std::filesystem::path file;
  AreaScenario scenario;
};

// Loads and checks all nine before anything runs; throws AreaFigureError.
std::vector<AreaFigureScenario> load_area_figure_scenarios(const std::filesystem::path& dir);

struct AreaFigureRun {
  AreaFigureCase which;
  std::string name;
  SimulationResult result;
};

// Runs each scenario with in-memory stores, calling on_done after each one.
std::vector<AreaFigureRun> run_area_figure(const std::vector<AreaFigureScenario>& scenarios,
                                           const std::function<void(const AreaFigureRun&)>& on_done = {});

// The run of (mode, policy); throws std::out_of_range if runs lacks it.
const AreaFigureRun& find_run(const std::vector<AreaFigureRun>& runs, ConnectionMode mode,
                              SensingPolicy policy);

}  // namespace covernet::core
