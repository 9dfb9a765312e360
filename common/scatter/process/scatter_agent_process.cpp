#include "scatter/process/scatter_agent_process.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "core/mission/run_folder.hpp"
#include "dds/lockstep_agent_host.hpp"
#include "dds/participant.hpp"
#include "process/clock_keys.hpp"
#include "process/hosted_agent.hpp"
#include "scatter/process/scatter_station_dashboard.hpp"
#include "scatter/replan_latency.hpp"
#include "scatter/scatter_mission.hpp"
#include "scatter/scatter_planner_agent.hpp"

namespace covernet::process {

namespace {
namespace fs = std::filesystem;

void append(std::ofstream& out, const std::vector<core::ScatterDrop>& drops) {
  for (const core::ScatterDrop& d : drops) out << core::scatter_drop_csv_row(d);
  if (!drops.empty()) out.flush();
  if (!out) throw std::runtime_error("cannot write scatter_run.csv (disk full?)");
}

// Rewrites the station's re-plan latencies when a re-plan was added, so that
// the file is whole at every step end (a kill leaves the last step's).
void write_replan_latency(const fs::path& file, const core::ScatterPlannerAgent& planner,
                          std::size_t& written) {
  if (planner.replan_ms().size() == written) return;
  core::write_text_file(file, core::replan_samples_json(planner.replan_ms()));
  written = planner.replan_ms().size();
}
}  // namespace

void run_scatter_agent(const AgentProcessOptions& o, const std::atomic<bool>& stop) {
  const core::ScatterMission mission(core::load_scatter_scenario_file(o.scenario_path));
  std::optional<GroundStationResources> station_resources = host_unless_ground_station(mission, o, stop);
  if (!station_resources) return;
  core::SqliteBundleStore& store = *station_resources->store;
  const dds::Participant& participant = *station_resources->participant;
  core::ScatterPlannerAgent planner(mission.planner_config(), store);
  spdlog::info("{}: {} drops on record", o.id, planner.drops().size());
  const fs::path csv = fs::path(o.run_dir) / "scatter_run.csv";
  std::ofstream out(csv, std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write " + csv.string());
  out << core::scatter_drop_csv_header();
  append(out, planner.take_new_drops());
  ScatterStationDashboard dashboard(mission, participant, planner, o.run_dir, o.http);
  const std::unique_ptr<core::PublishedStepsLog> published = open_published_steps_log(o);
  dds::LockstepAgentHost host(participant, planner, o.clock_mode, agent_clock_key(o.id, &stop));
  host.keep_published_steps(published.get(), {&store});
  const fs::path latency_file = fs::path(o.run_dir) / core::kReplanLatencyFile;
  std::size_t latencies_written = 0;
  host.on_step([&](const core::StepInput&, const core::StepOutput&) {
    write_replan_latency(latency_file, planner, latencies_written);
    const std::vector<core::ScatterDrop> drops = planner.take_new_drops();
    for (const core::ScatterDrop& d : drops) {
      spdlog::info("{}: sensor {} from {} landed at ({:.3f}, {:.3f}), delta {:.4f}", o.id, d.sensor + 1,
                   d.drone, d.landed.x, d.landed.y, d.delta);
    }
    append(out, drops);
    dashboard.after_step();
  });
  host.stop_when(&stop);
  host.run();
  dashboard.finish(o.linger_s, &stop);
  spdlog::info("{}: {} of {} drops recorded", o.id, planner.drops().size(), mission.scenario().sensors);
}

}  // namespace covernet::process
