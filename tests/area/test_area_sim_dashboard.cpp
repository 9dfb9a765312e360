// AreaSimDashboard: `covernet sim --event-log` records what the ground
// station's dashboard would have shown, so `covernet replay` can show a
// simulated mission; the same scenario gives the same log.
#include "area/area_sim_dashboard.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "area/area_simulation.hpp"
#include "core/dashboard/dashboard_json.hpp"
#include "core/dashboard/event_log.hpp"

using namespace covernet::core;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("covernet-sim-dashboard-" + std::to_string(getpid()) + "-" + name);
  fs::remove_all(dir);
  return dir;
}

SimulationResult simulate_with_log(const fs::path& log) {
  SimulationOptions options;
  options.event_log = log;
  return simulate_area(
      load_area_scenario_file(COVERNET_SOURCE_DIR "/tests/integration/scenarios/small-bfs-mobile.yaml"),
      options);
}

std::string file_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(AreaSimDashboard, TheLogEndsWithWhatTheSimulationSummarises) {
  const fs::path dir = fresh_dir("summary");
  const SimulationResult result = simulate_with_log(dir / kDashboardEventLog);
  const std::vector<DashboardEvent> events = read_event_log(dir / kDashboardEventLog);
  ASSERT_GE(events.size(), 3u);
  EXPECT_EQ(events.front().kind, "mission");
  EXPECT_EQ(events.back().kind, "end");

  std::set<std::string> moving;
  std::map<std::string, nlohmann::json> last_counters;
  double last_mscr = -1;
  std::size_t blocks = 0;
  for (const DashboardEvent& e : events) {
    if (e.kind == "telemetry") moving.insert(e.fields.at("agent").get<std::string>());
    if (e.kind == "counters")
      last_counters[e.fields.at("agent").get<std::string>()] = e.fields.at("counters");
    if (e.kind == "mscr") last_mscr = e.fields.at("mscr").get<double>();
    if (e.kind == "block") ++blocks;
  }
  EXPECT_DOUBLE_EQ(last_mscr, result.summary.final_mscr);
  EXPECT_GT(blocks, 0u);
  ASSERT_EQ(last_counters.size(), result.run.counters.size()) << "every agent's counters";
  for (const auto& [agent, counters] : result.run.counters) {
    EXPECT_EQ(last_counters[agent], counters_json(counters)) << agent;
  }
  for (const std::string sn : {"sn0", "sn1", "sn2", "sn3", "gn0"}) EXPECT_TRUE(moving.contains(sn)) << sn;
  fs::remove_all(dir);
}

TEST(AreaSimDashboard, TheSameScenarioGivesTheSameLog) {
  const fs::path a = fresh_dir("a");
  const fs::path b = fresh_dir("b");
  simulate_with_log(a / kDashboardEventLog);
  simulate_with_log(b / kDashboardEventLog);
  EXPECT_EQ(file_text(a / kDashboardEventLog), file_text(b / kDashboardEventLog));
  fs::remove_all(a);
  fs::remove_all(b);
}
