#include "area/process/area_kind.hpp"

#include <cstdio>

#include "area/area_host_links.hpp"
#include "area/area_mission.hpp"
#include "area/area_run_output.hpp"
#include "area/process/area_agent_process.hpp"

namespace covernet::process {

namespace {

class AreaLoadedMission final : public LoadedMission {
 public:
  AreaLoadedMission(core::AreaScenario scenario, core::MissionPlan plan)
      : LoadedMission(std::move(plan)), scenario_(std::move(scenario)) {}

  void simulate(const core::SimulationOptions& options, const std::string& out, bool quiet) const override {
    core::run_area_sim(scenario_, options, out, quiet);
  }
  bool simulates_faults() const override { return false; }
  bool simulates_event_log() const override { return true; }
  void write_run_results(const std::string& out, const core::RunEnd& end) const override {
    core::finish_area_run(scenario_, out, end);
  }
  std::string progress_figures(double mscr, std::uint64_t delivered, std::uint64_t generated) const override {
    char text[96];
    std::snprintf(text, sizeof text, "MSCR %.4f   delivered %5llu / %5llu", mscr,
                  static_cast<unsigned long long>(delivered), static_cast<unsigned long long>(generated));
    return text;
  }

 private:
  const core::AreaScenario scenario_;
};

class AreaKind final : public MissionKindSupport {
 public:
  std::string name() const override { return "area"; }
  std::unique_ptr<const LoadedMission> load(const std::string& path) const override {
    core::AreaScenario scenario = core::load_area_scenario_file(path);
    core::MissionPlan plan = core::plan_mission<core::AreaMission>(scenario, path);
    // Only area scenarios have links with impairments; the other kinds' hosts talk over clean links.
    plan.links = core::area_host_links(plan.agents, scenario);
    return std::make_unique<AreaLoadedMission>(std::move(scenario), std::move(plan));
  }
  void run_agent(const AgentProcessOptions& options, const std::atomic<bool>& stop) const override {
    run_area_agent(options, stop);
  }
};

}  // namespace

const MissionKindSupport& area_kind() {
  static const AreaKind kind;
  return kind;
}

}  // namespace covernet::process
