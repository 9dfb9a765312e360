#include "scatter/scatter_summary.hpp"

#include "core/mission/run_end.hpp"
#include "core/mission/run_folder.hpp"
#include "scatter/scatter_map.hpp"

namespace covernet::core {

ScatterSummary summarize_scatter(const ScatterScenario& scenario,
                                 const std::map<std::string, AgentCounters>& agents,
                                 const std::vector<ScatterDrop>& drops) {
  ScatterSummary s;
  s.scenario = scenario.name;
  s.method = to_string(scenario.method);
  s.drones = scenario.drone_count();
  s.sensors = scenario.sensors;
  s.agents = agents;
  for (const auto& [id, c] : agents) {
    s.drops_made += c.generated;
    s.rejected += c.rejected;
  }
  s.drops_recorded = drops.size();
  if (!drops.empty()) s.cumulative_delta = drops.back().cumulative_delta;
  return s;
}

nlohmann::json to_json(const ScatterSummary& s) {
  nlohmann::json agents = nlohmann::json::object();
  for (const auto& [id, c] : s.agents) {
    agents[id] = {{"drops_made", c.generated}, {"drops_recorded", c.delivered}, {"rejected", c.rejected}};
  }
  nlohmann::json j{{"scenario", s.scenario},
                   {"kind", "scatter"},
                   {"method", s.method},
                   {"drones", s.drones},
                   {"sensors", s.sensors},
                   {"drops_made", s.drops_made},
                   {"drops_recorded", s.drops_recorded},
                   {"rejected", s.rejected},
                   {"cumulative_delta", s.cumulative_delta},
                   {"agents", agents}};
  add_run_end_json(j, s);
  add_replan_latency_json(j, s.replan);
  return j;
}

void write_scatter_run_folder(const std::string& dir, const ScatterScenario& scenario,
                              const ScatterSummary& summary, const std::vector<ScatterDrop>& drops,
                              bool write_csv) {
  const std::filesystem::path root(dir);
  std::filesystem::create_directories(root);
  write_text_file(root / "summary.json", to_json(summary).dump(2) + "\n");
  if (write_csv) write_text_file(root / "scatter_run.csv", scatter_drops_csv(drops));
  std::vector<ScatterPoint> homes;
  for (int i = 0; i < scenario.drone_count(); ++i) homes.push_back(scenario.landing_model(i).start);
  const std::string title = (scenario.name.empty() ? std::string("scatter mission") : scenario.name) + " (" +
                            to_string(scenario.method) + ", " + std::to_string(drops.size()) + " drops)";
  write_text_file(root / "scatter_map.svg", scatter_map_svg(scenario.candidates(), homes, drops, title));
}

}  // namespace covernet::core
