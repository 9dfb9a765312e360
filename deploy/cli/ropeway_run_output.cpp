#include "ropeway_run_output.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "core/mission/mission_summary.hpp"
#include "core/mission/ropeway_simulation.hpp"
#include "core/scenario/scenario_error.hpp"
#include "exit_codes.hpp"

namespace covernet::cli {

namespace {
void write_outputs(const std::string& dir, const nlohmann::json& summary) {
  core::write_text_file(std::filesystem::path(dir) / "summary.json", summary.dump(2) + "\n");
}

std::string scores_line(const nlohmann::json& s) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "H1 %.4f  H2 %.4f  H3 %.4f  H4 %.4f  H5 %.4f", s.at("h1").get<double>(),
                s.at("h2").get<double>(), s.at("h3").get<double>(), s.at("h4").get<double>(),
                s.at("h5").get<double>());
  return buf;
}
}  // namespace

int run_ropeway_sim(const RopewaySimOptions& o) {
  const auto wall_start = std::chrono::steady_clock::now();
  core::RopewayScenario scenario;
  try {
    scenario = core::load_ropeway_scenario_file(o.scenario);
  } catch (const core::ScenarioError& e) {
    std::cerr << "covernet sim: " << e.located(o.scenario) << "\n";
    return kExitBadInput;
  }
  if (scenario.name.empty()) scenario.name = std::filesystem::path(o.scenario).stem().string();
  core::reset_run_folder(o.out);
  core::SimulationOptions options;
  if (!o.memory_stores) options.store_dir = std::filesystem::path(o.out) / "stores";
  options.skip_idle = !o.every_step;
  const core::RopewaySimulationResult result = core::simulate_ropeway(scenario, options);

  std::string csv = core::coverage_csv_header();
  for (const core::CoverageRow& row : result.rows) csv += core::coverage_csv_row(row);
  const std::filesystem::path dir(o.out);
  core::write_text_file(dir / "coverage.csv", csv);
  core::write_text_file(dir / "coverage.json", result.coverage.dump(2) + "\n");
  core::RopewayRunInfo run;
  run.mode = "sim";
  run.processes = 1;
  run.sim_end = static_cast<double>(result.run.last_step) * scenario.dt;
  run.steps_executed = result.run.steps_executed;
  run.reached_time_limit = result.run.reached_limit;
  run.agents = result.run.counters;
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const nlohmann::json summary = core::ropeway_summary_json(scenario, result.coverage, run);
  write_outputs(o.out, summary);
  print_ropeway_summary(std::cout, summary, o.out);
  return kExitOk;
}

int finish_ropeway_run(const core::RopewayScenario& scenario, const std::string& out, const core::RopewayRunInfo& run) {
  nlohmann::json coverage;
  try {
    std::ifstream in(std::filesystem::path(out) / "coverage.json", std::ios::binary);
    if (!in) throw std::runtime_error("coverage.json is missing");
    coverage = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    std::cerr << "covernet run: cannot read the ground station's coverage: " << e.what() << "\n";
    return kExitFailure;
  }
  const nlohmann::json summary = core::ropeway_summary_json(scenario, coverage, run);
  write_outputs(out, summary);
  print_ropeway_summary(std::cout, summary, out);
  return kExitOk;
}

void print_ropeway_summary(std::ostream& out, const nlohmann::json& s, const std::string& dir) {
  const nlohmann::json& c = s.at("coverage");
  out << "mission  " << s.at("scenario").get<std::string>() << " (ropeway, " << s.at("method").get<std::string>()
      << " plan, " << s.at("cameras").get<std::size_t>() << " cameras, " << s.at("schedule").get<std::string>()
      << "; " << s.at("mode").get<std::string>() << ", " << s.at("processes").get<std::uint64_t>() << " process"
      << (s.at("processes").get<std::uint64_t>() == 1 ? "" : "es") << ")\n";
  out << "points   " << s.at("monitoring_points").get<std::size_t>() << ", observations "
      << s.at("observations_delivered").get<std::uint64_t>() << " delivered of "
      << s.at("observations_made").get<std::uint64_t>() << " made\n";
  out << "coverage [0, " << c.at("horizon").get<double>() << " s]  " << scores_line(c.at("scores")) << "\n";
  for (const nlohmann::json& l : c.at("lost")) {
    out << "lost     " << l.at("camera").get<std::string>() << " at t = " << l.at("t").get<double>() << " s\n";
  }
  if (c.contains("failure")) {
    const nlohmann::json& f = c.at("failure");
    for (const char* when : {"before", "after"}) {
      if (f.at(when).is_null()) continue;
      const nlohmann::json& w = f.at(when);
      char buf[120];
      std::snprintf(buf, sizeof buf, "%-6s   [%g, %g s]  ", when, w.at("from").get<double>(), w.at("to").get<double>());
      out << buf << scores_line(w.at("scores"));
      std::snprintf(buf, sizeof buf, "  dead camera's points: min C_u %.4f\n", w.at("dead_camera_points_min").get<double>());
      out << buf;
    }
  }
  char buf[200];
  std::snprintf(buf, sizeof buf, "time     sim end %.1f s, %llu steps executed, wall %.2f s%s\n",
                s.at("sim_end").get<double>(), static_cast<unsigned long long>(s.at("steps_executed").get<std::uint64_t>()),
                s.at("wall_s").get<double>(), s.at("reached_time_limit").get<bool>() ? " (stopped at time.limit)" : "");
  out << buf;
  out << "files    " << dir << "/coverage.csv, " << dir << "/coverage.json, " << dir << "/summary.json\n";
}

}  // namespace covernet::cli
