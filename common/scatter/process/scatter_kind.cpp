#include "scatter/process/scatter_kind.hpp"

#include <cstdio>

#include "scatter/process/scatter_agent_process.hpp"
#include "scatter/scatter_mission.hpp"
#include "scatter/scatter_run_output.hpp"

namespace covernet::process {

namespace {

class ScatterLoadedMission final : public LoadedMission {
 public:
  ScatterLoadedMission(core::ScatterScenario scenario, core::MissionPlan plan)
      : LoadedMission(std::move(plan)), scenario_(std::move(scenario)) {}

  void simulate(const core::SimulationOptions& options, const std::string& out, bool) const override {
    core::run_scatter_sim(scenario_, options, out);
  }
  bool simulates_faults() const override { return false; }
  void write_run_results(const std::string& out, const core::RunEnd& end) const override {
    core::finish_scatter_run(scenario_, out, end);
  }
  // The drones "generate" drops and the station "delivers" (records) them.
  std::string progress_figures(double, std::uint64_t delivered, std::uint64_t generated) const override {
    char text[96];
    std::snprintf(text, sizeof text, "drops recorded %3llu / made %3llu",
                  static_cast<unsigned long long>(delivered), static_cast<unsigned long long>(generated));
    return text;
  }

 private:
  const core::ScatterScenario scenario_;
};

class ScatterKind final : public MissionKindSupport {
 public:
  std::string name() const override { return "scatter"; }
  std::unique_ptr<const LoadedMission> load(const std::string& path) const override {
    core::ScatterScenario scenario = core::load_scatter_scenario_file(path);
    core::MissionPlan plan = core::plan_mission<core::ScatterMission>(scenario, path);
    return std::make_unique<ScatterLoadedMission>(std::move(scenario), std::move(plan));
  }
  void run_agent(const AgentProcessOptions& options, const std::atomic<bool>& stop) const override {
    run_scatter_agent(options, stop);
  }
};

}  // namespace

const MissionKindSupport& scatter_kind() {
  static const ScatterKind kind;
  return kind;
}

}  // namespace covernet::process
