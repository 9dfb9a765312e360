#include "process/scatter_agent_process.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "core/agents/scatter_planner_agent.hpp"
#include "core/dtn/sqlite_bundle_store.hpp"
#include "core/mission/scatter_mission.hpp"
#include "core/scenario/scenario_error.hpp"
#include "dds/lockstep_agent_host.hpp"
#include "dds/participant.hpp"

namespace covernet::process {

namespace {
namespace fs = std::filesystem;

std::atomic<bool> g_stop{false};
extern "C" void on_scatter_stop_signal(int) { g_stop = true; }

void append(std::ofstream& out, const std::vector<core::ScatterDrop>& drops) {
  for (const core::ScatterDrop& d : drops) out << core::scatter_drop_csv_row(d);
  if (!drops.empty()) out.flush();
}
}  // namespace

int run_scatter_agent(int argc, char** argv, const char* role) {
  std::string scenario_path;
  std::string id;
  std::string run_dir;
  std::string mode = "lockstep";
  CLI::App app{std::string("covernet-") + role + ": one agent of a scatter mission on the DDS bus"};
  app.add_option("--scenario", scenario_path, "Scatter scenario file")->required();
  app.add_option("--id", id, "Agent id in the mission (e.g. uav0, ground_station)")->required();
  app.add_option("--run-dir", run_dir, "Run folder: stores/ and scatter_run.csv go there")->required();
  app.add_option("--mode", mode, "Clock mode")->check(CLI::IsMember({"lockstep", "realtime"}));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  spdlog::set_pattern("[%H:%M:%S.%e] [%l] %v");
  std::signal(SIGTERM, on_scatter_stop_signal);
  std::signal(SIGINT, on_scatter_stop_signal);

  try {
    const core::ScatterMission mission(core::load_scatter_scenario_file(scenario_path));
    const auto& agents = mission.agents();
    auto spec = std::find_if(agents.begin(), agents.end(), [&](const auto& a) { return a.id == id; });
    if (spec == agents.end() || spec->role != role) {
      spdlog::error("'{}' is not a {} of this mission", id, role);
      return 2;
    }
    const fs::path stores = fs::path(run_dir) / "stores";
    fs::create_directories(stores);
    core::SqliteBundleStore store(stores / (id + ".db"));

    dds::ParticipantOptions options;
    options.name = "covernet-" + id;
    dds::Participant participant(options);
    const dds::ClockMode clock_mode = mode == "realtime" ? dds::ClockMode::realtime : dds::ClockMode::lockstep;

    if (spec->role == "ground_station") {
      core::ScatterPlannerAgent planner(mission.planner_config(), store);
      spdlog::info("{}: {} drops on record", id, planner.drops().size());
      const fs::path csv = fs::path(run_dir) / "scatter_run.csv";
      std::ofstream out(csv, std::ios::trunc);
      if (!out) throw std::runtime_error("cannot write " + csv.string());
      out << core::scatter_drop_csv_header();
      append(out, planner.take_new_drops());
      dds::LockstepAgentHost host(participant, planner, clock_mode);
      host.on_step([&](const core::StepInput&, const core::StepOutput&) {
        const std::vector<core::ScatterDrop> drops = planner.take_new_drops();
        for (const core::ScatterDrop& d : drops) {
          spdlog::info("{}: sensor {} from {} landed at ({:.3f}, {:.3f}), delta {:.4f}", id, d.sensor + 1,
                       d.drone, d.landed.x, d.landed.y, d.delta);
        }
        append(out, drops);
      });
      host.stop_when(&g_stop);
      host.run();
      spdlog::info("{}: {} of {} drops recorded", id, planner.drops().size(), mission.scenario().sensors);
    } else {
      std::unique_ptr<core::Agent> agent = mission.make_agent(id, store);
      dds::LockstepAgentHost host(participant, *agent, clock_mode);
      host.stop_when(&g_stop);
      host.run();
    }
    return 0;
  } catch (const core::ScenarioError& e) {
    spdlog::error("{}", e.located(scenario_path));
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}: {}", id, e.what());
    return 1;
  }
}

}  // namespace covernet::process
