#include "process/area_agent_process.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "core/mission/area_mission.hpp"
#include "core/agents/ground_station_agent.hpp"
#include "core/dtn/report_log.hpp"
#include "core/scenario/scenario_error.hpp"
#include "core/dtn/sqlite_bundle_store.hpp"
#include "dds/lockstep_agent_host.hpp"
#include "dds/mscr_status_publisher.hpp"
#include "dds/participant.hpp"
#include "process/ground_station_dashboard.hpp"

namespace covernet::process {

namespace {
namespace fs = std::filesystem;

// SIGTERM/SIGINT end the step loop so the participant is deleted cleanly
// (which also removes its shared-memory files).
std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop = true; }

// Appends the ground station's new MSCR rows to <run>/mscr.csv as they happen,
// so a killed station leaves everything up to its last step on disk.
class TimelineFile {
 public:
  TimelineFile(const fs::path& path, const core::MscrTimeline& restored) : out_(path, std::ios::trunc) {
    if (!out_) throw std::runtime_error("cannot write " + path.string());
    out_ << restored.csv_header();
    for (const core::MscrRow& row : restored.rows()) out_ << core::MscrTimeline::csv_row(row);
    out_.flush();
  }
  void append(const std::vector<core::MscrRow>& rows) {
    for (const core::MscrRow& row : rows) out_ << core::MscrTimeline::csv_row(row);
    if (!rows.empty()) out_.flush();
  }

 private:
  std::ofstream out_;
};
}  // namespace

int run_area_agent(int argc, char** argv, const char* role) {
  std::string scenario_path;
  std::string id;
  std::string run_dir;
  std::string mode = "lockstep";
  std::string http;
  double linger_s = 0.0;
  CLI::App app{std::string("covernet-") + role + ": one agent of an area mission on the DDS bus"};
  app.add_option("--scenario", scenario_path, "Area scenario file")->required();
  app.add_option("--id", id, "Agent id in the mission (e.g. sn0, gn0)")->required();
  app.add_option("--run-dir", run_dir, "Run folder: stores/ and mscr.csv go there")->required();
  app.add_option("--mode", mode, "Clock mode")->check(CLI::IsMember({"lockstep", "realtime"}));
  if (std::string(role) == "ground_station") {
    app.add_option("--http", http, "Serve the dashboard at ADDR:PORT (port 0: any free one)");
    app.add_option("--linger", linger_s, "Keep serving the dashboard this many seconds after the mission")
        ->check(CLI::Range(0.0, 86400.0));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  spdlog::set_pattern("[%H:%M:%S.%e] [%l] %v");
  std::optional<core::HttpAddress> address;
  if (!http.empty()) {
    try {
      address = core::parse_http_address(http);
    } catch (const std::invalid_argument& e) {
      spdlog::error("{}: --http {}", id, e.what());
      return 2;
    }
  }
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGINT, on_stop_signal);

  try {
    const core::AreaMission mission(core::load_area_scenario_file(scenario_path));
    const auto& agents = mission.agents();
    auto spec = std::find_if(agents.begin(), agents.end(), [&](const auto& a) { return a.id == id; });
    if (spec == agents.end() || spec->role != role) {
      spdlog::error("'{}' is not a {} of this mission", id, role);
      return 2;
    }
    const fs::path stores = fs::path(run_dir) / "stores";
    fs::create_directories(stores);
    core::SqliteBundleStore store(stores / (id + ".db"));
    spdlog::info("{}: store {} holds {} bundles", id, (stores / (id + ".db")).string(), store.size());

    dds::ParticipantOptions options;
    options.name = "covernet-" + id;
    dds::Participant participant(options);
    const dds::ClockMode clock_mode = mode == "realtime" ? dds::ClockMode::realtime : dds::ClockMode::lockstep;

    if (spec->role == "ground_station") {
      core::ReportLog log(stores / (id + "-reports.db"));
      core::GroundStationAgent station(mission.ground_station_config(), store, mission.contacts(), &log);
      spdlog::info("{}: {} reports on record, MSCR {:.4f}", id, station.delivered(), station.mscr().mscr());
      TimelineFile timeline(fs::path(run_dir) / "mscr.csv", station.timeline());
      GroundStationDashboard dashboard(mission, participant, station, run_dir, address);
      dds::LockstepAgentHost host(participant, station, clock_mode);
      dds::MscrStatusPublisher status(participant);
      host.on_step([&](const core::StepInput&, const core::StepOutput& out) {
        const std::vector<core::MscrRow> rows = station.take_new_rows();
        timeline.append(rows);
        dashboard.after_step(rows);
        if (!rows.empty()) status.publish(rows.back(), out.counters);
      });
      host.report_mscr([&] { return station.mscr().mscr(); });
      host.stop_when(&g_stop);
      host.run();
      dashboard.finish(linger_s, &g_stop);
      spdlog::info("{}: delivered {}, rejected {}, final MSCR {:.6f}", id, station.delivered(),
                   station.rejected(), station.mscr().mscr());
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
