#include "area/area_run_output.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "area/area_simulation.hpp"
#include "area/area_summary_printer.hpp"
#include "area/mission_summary.hpp"
#include "core/dashboard/link_packets.hpp"
#include "core/dashboard/link_quality_tracker.hpp"

namespace covernet::core {

void run_area_sim(const AreaScenario& scenario, const SimulationOptions& options, const std::string& out,
                  bool) {
  const SimulationResult result = simulate_area(scenario, options);
  write_run_folder(out, result.summary, result.timeline);
  print_area_summary(std::cout, result.summary, out);
}

namespace {

// The ground station's final link figures with the launcher's last --netns
// packet counts; null if the station wrote none (dashboard never started).
nlohmann::json measured_links(const std::filesystem::path& run_dir) {
  const std::filesystem::path links = run_dir / kLinksFile;
  if (!std::filesystem::exists(links)) return nullptr;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_text_file(links));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(links.string() + ": " + e.what());
  }
  return with_packets(std::move(j), read_link_packets(run_dir / kLinkPacketsFile));
}

MscrTimeline station_timeline(const std::string& out) {
  try {
    return MscrTimeline::from_csv(read_text_file(std::filesystem::path(out) / "mscr.csv"));
  } catch (const std::exception& e) {
    throw StationOutputError(std::string("cannot read the ground station's timeline: ") + e.what());
  }
}

}  // namespace

void finish_area_run(const AreaScenario& scenario, const std::string& out, const RunEnd& end) {
  const MscrTimeline timeline = station_timeline(out);
  MissionSummary summary = summarize(end.agents, timeline);
  summary.scenario = scenario.name;
  stamp_run_end(summary, end);
  try {
    summary.links = measured_links(out);
  } catch (const std::exception& e) {
    std::cerr << "covernet run: warning: no link figures in the summary: " << e.what() << "\n";
  }
  summary.error = summary_contradiction(summary);
  write_run_folder(out, summary, timeline, /*write_csv=*/false);
  print_area_summary(std::cout, summary, out);
  if (!summary.error.empty()) throw StationOutputError(out + "/summary.json: " + summary.error);
}

}  // namespace covernet::core
