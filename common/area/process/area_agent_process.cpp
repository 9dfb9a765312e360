#include "area/process/area_agent_process.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <utility>
#include <vector>

#include "area/area_mission.hpp"
#include "area/ground_station_agent.hpp"
#include "area/process/ground_station_dashboard.hpp"
#include "core/dtn/contact_model.hpp"
#include "core/dtn/report_log.hpp"
#include "dds/lockstep_agent_host.hpp"
#include "dds/mscr_status_publisher.hpp"
#include "dds/participant.hpp"
#include "process/clock_keys.hpp"
#include "process/hosted_agent.hpp"

namespace covernet::process {

namespace {
namespace fs = std::filesystem;

// Appends the ground station's new MSCR rows to <run>/mscr.csv as they happen,
// so a killed station leaves everything up to its last step on disk.
class TimelineFile {
 public:
  TimelineFile(const fs::path& path, const core::MscrTimeline& restored)
      : path_(path), out_(path, std::ios::trunc) {
    if (!out_) throw std::runtime_error("cannot write " + path.string());
    out_ << restored.csv_header();
    for (const core::MscrRow& row : restored.rows()) out_ << core::MscrTimeline::csv_row(row);
    flush();
  }
  void append(const std::vector<core::MscrRow>& rows) {
    for (const core::MscrRow& row : rows) out_ << core::MscrTimeline::csv_row(row);
    if (!rows.empty()) flush();
  }

 private:
  // A full disk must stop the station, not leave a timeline with holes.
  void flush() {
    out_.flush();
    if (!out_) throw std::runtime_error("cannot write " + path_.string() + " (disk full?)");
  }

  fs::path path_;
  std::ofstream out_;
};
}  // namespace

void run_area_agent(const AgentProcessOptions& o, const std::atomic<bool>& stop) {
  core::AreaScenario scenario = core::load_area_scenario_file(o.scenario_path);
  scenario.measured_ack_timeout = o.measured_ack_timeout(scenario.ack_timeout_steps, scenario.dt);
  const core::AreaMission mission(std::move(scenario));
  // The agent's links, and their application-level transport model.
  auto configure = [&](dds::LockstepAgentHost& host) {
    host.talk_to(mission.peers_of(o.id));
    if (!o.model_transport) return;
    host.impair_transport(
        [&mission, id = o.id](const std::string& to) {
          const core::LinkSpec* link = mission.link_between(id, to);
          return link ? core::TransportImpairment{link->packet_loss, link->bandwidth}
                      : core::TransportImpairment{};
        },
        core::mix64(mission.scenario().seed ^ core::stable_hash(o.id)));
  };
  std::optional<GroundStationResources> station_resources =
      host_unless_ground_station(mission, o, stop, configure);
  if (!station_resources) return;
  core::SqliteBundleStore& store = *station_resources->store;
  const dds::Participant& participant = *station_resources->participant;
  core::ReportLog log(o.stores() / (o.id + "-reports.db"));
  core::GroundStationAgent station(mission.ground_station_config(), store, mission.contacts(), &log);
  spdlog::info("{}: {} reports on record, MSCR {:.4f}", o.id, station.delivered(), station.mscr().mscr());
  TimelineFile timeline(fs::path(o.run_dir) / "mscr.csv", station.timeline());
  GroundStationDashboard dashboard(mission, participant, station, o.run_dir, o.http);
  const std::unique_ptr<core::PublishedStepsLog> published = open_published_steps_log(o);
  dds::LockstepAgentHost host(participant, station, o.clock_mode, agent_clock_key(o.id, &stop));
  // The station's step commits the report log, then the custody store.
  host.keep_published_steps(published.get(), {&log, &store});
  configure(host);
  dds::MscrStatusPublisher status(participant);
  host.on_step([&](const core::StepInput&, const core::StepOutput& out) {
    const std::vector<core::MscrRow> rows = station.take_new_rows();
    timeline.append(rows);
    dashboard.after_step(rows);
    if (!rows.empty()) status.publish(rows.back(), out.counters);
  });
  host.report_mscr([&] { return station.mscr().mscr(); });
  host.stop_when(&stop);
  host.run();
  dashboard.finish(o.linger_s, &stop);
  spdlog::info("{}: delivered {}, rejected {}, final MSCR {:.6f}", o.id, station.delivered(),
               station.rejected(), station.mscr().mscr());
}

}  // namespace covernet::process
