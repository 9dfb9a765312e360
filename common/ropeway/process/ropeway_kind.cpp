#include "ropeway/process/ropeway_kind.hpp"

#include <cstdio>

#include "ropeway/process/ropeway_agent_process.hpp"
#include "ropeway/ropeway_mission.hpp"
#include "ropeway/ropeway_run_output.hpp"

namespace covernet::process {

namespace {

class RopewayLoadedMission final : public LoadedMission {
 public:
  RopewayLoadedMission(core::RopewayScenario scenario, core::MissionPlan plan)
      : LoadedMission(std::move(plan)), scenario_(std::move(scenario)) {}

  void simulate(const core::SimulationOptions& options, const std::string& out, bool) const override {
    core::run_ropeway_sim(scenario_, options, out);
  }
  // Kills for good are simulated (the camera is lost); a restart or a freeze changes no result.
  bool simulates_faults() const override { return true; }
  void write_run_results(const std::string& out, const core::RunEnd& end) const override {
    core::finish_ropeway_run(scenario_, out, end);
  }
  // The cameras "generate" observations, the station "delivers" them.
  std::string progress_figures(double, std::uint64_t delivered, std::uint64_t generated) const override {
    char text[96];
    std::snprintf(text, sizeof text, "observations delivered %5llu / made %5llu",
                  static_cast<unsigned long long>(delivered), static_cast<unsigned long long>(generated));
    return text;
  }

 private:
  const core::RopewayScenario scenario_;
};

class RopewayKind final : public MissionKindSupport {
 public:
  std::string name() const override { return "ropeway"; }
  std::unique_ptr<const LoadedMission> load(const std::string& path) const override {
    core::RopewayScenario scenario = core::load_ropeway_scenario_file(path);
    core::MissionPlan plan = core::plan_mission<core::RopewayMission>(scenario, path);
    return std::make_unique<RopewayLoadedMission>(std::move(scenario), std::move(plan));
  }
  void run_agent(const AgentProcessOptions& options, const std::atomic<bool>& stop) const override {
    run_ropeway_agent(options, stop);
  }
};

}  // namespace

const MissionKindSupport& ropeway_kind() {
  static const RopewayKind kind;
  return kind;
}

}  // namespace covernet::process
