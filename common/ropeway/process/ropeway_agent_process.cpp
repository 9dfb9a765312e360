#include "ropeway/process/ropeway_agent_process.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <utility>

#include "core/mission/run_folder.hpp"
#include "dds/coverage_status_publisher.hpp"
#include "dds/lockstep_agent_host.hpp"
#include "process/clock_keys.hpp"
#include "process/hosted_agent.hpp"
#include "ropeway/process/ropeway_station_dashboard.hpp"
#include "ropeway/ropeway_mission.hpp"
#include "ropeway/ropeway_output.hpp"

namespace covernet::process {

namespace fs = std::filesystem;

void run_ropeway_agent(const AgentProcessOptions& o, const std::atomic<bool>& stop) {
  core::RopewayScenario scenario = core::load_ropeway_scenario_file(o.scenario_path);
  scenario.measured_ack_timeout = o.measured_ack_timeout(scenario.ack_timeout_steps, scenario.dt);
  const core::RopewayMission mission(std::move(scenario));
  std::optional<GroundStationResources> station_resources = host_unless_ground_station(mission, o, stop);
  if (!station_resources) return;
  const std::unique_ptr<core::SqliteBundleStore>& store = station_resources->store;
  const std::unique_ptr<dds::Participant>& participant = station_resources->participant;
  core::RopewayStationAgent station(mission.station_config(), *store, mission.contacts());
  const fs::path csv = fs::path(o.run_dir) / "coverage.csv";
  std::ofstream out(csv, std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write " + csv.string());
  out << core::coverage_csv_header();
  RopewayStationDashboard dashboard(mission, *participant, station, o.run_dir, o.http);
  dds::CoverageStatusPublisher status(*participant);
  std::size_t lost_reported = 0;
  dds::LockstepAgentHost host(*participant, station, o.clock_mode, agent_clock_key(o.id, &stop));
  host.on_step([&](const core::StepInput& in, const core::StepOutput&) {
    const std::vector<core::CoverageRow> rows = station.take_new_rows();
    for (const core::CoverageRow& row : rows) out << core::coverage_csv_row(row);
    if (!rows.empty()) {
      out.flush();
      if (!out) throw std::runtime_error("cannot write " + csv.string() + " (disk full?)");
      const double until = std::min(in.time, mission.scenario().horizon);
      status.publish(in.time, station.coverage().ratios(0.0, until), rows.back().scores);
    }
    for (; lost_reported < station.lost().size(); ++lost_reported) {
      spdlog::warn("{}: camera {} lost at t = {} s", o.id, station.lost()[lost_reported].camera, in.time);
    }
    dashboard.after_step();
  });
  host.stop_when(&stop);
  host.run();
  core::write_text_file(fs::path(o.run_dir) / "coverage.json",
                        core::coverage_json(mission.scenario(), station).dump(2) + "\n");
  dashboard.finish(o.linger_s, &stop);
  spdlog::info("{}: {} observations, coverage.json written", o.id, station.observations());
}

}  // namespace covernet::process
