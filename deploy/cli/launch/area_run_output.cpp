#include "launch/area_run_output.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "area/area_simulation.hpp"
#include "area/mission_summary.hpp"
#include "core/dashboard/link_packets.hpp"
#include "core/dashboard/link_quality_tracker.hpp"
#include "exit_codes.hpp"
#include "launch/summary_printer.hpp"

namespace covernet::cli {

int run_area_sim(const core::AreaScenario& scenario, const SimOptions& o) {
  note_ignored_faults(scenario.faults.size());
  core::SimulationOptions options = prepare_simulation(o);
  if (!o.quiet) {
    options.progress = [last = -1.0](const core::RunProgress& p) mutable {
      if (p.time - last < 2000.0) return;
      last = p.time;
      std::fprintf(stderr, "\r  sim t = %8.1f s  (%llu steps executed)", p.time,
                   static_cast<unsigned long long>(p.steps_executed));
    };
  }
  const core::SimulationResult result = core::simulate_area(scenario, options);
  if (!o.quiet) std::fprintf(stderr, "\n");
  core::write_run_folder(o.out, result.summary, result.timeline);
  print_summary(std::cout, result.summary, o.out);
  return kExitOk;
}

namespace {

// The ground station's final link figures with the launcher's last --netns
// packet counts; null if the station wrote none (dashboard never started).
nlohmann::json measured_links(const std::filesystem::path& run_dir) {
  const std::filesystem::path links = run_dir / core::kLinksFile;
  if (!std::filesystem::exists(links)) return nullptr;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(core::read_text_file(links));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(links.string() + ": " + e.what());
  }
  return core::with_packets(std::move(j), core::read_link_packets(run_dir / core::kLinkPacketsFile));
}

}  // namespace

int finish_area_run(const core::AreaScenario& scenario, const std::string& out, const core::RunEnd& end) {
  core::MscrTimeline timeline(scenario.depth);
  try {
    timeline = core::MscrTimeline::from_csv(core::read_text_file(std::filesystem::path(out) / "mscr.csv"));
  } catch (const std::exception& e) {
    std::cerr << "covernet run: cannot read the ground station's timeline: " << e.what() << "\n";
    return kExitFailure;
  }
  core::MissionSummary summary = core::summarize(end.agents, timeline);
  summary.scenario = scenario.name;
  core::stamp_run_end(summary, end);
  try {
    summary.links = measured_links(out);
  } catch (const std::exception& e) {
    std::cerr << "covernet run: warning: no link figures in the summary: " << e.what() << "\n";
  }
  core::write_run_folder(out, summary, timeline, /*write_csv=*/false);
  print_summary(std::cout, summary, out);
  return kExitOk;
}

}  // namespace covernet::cli
