#include "ropeway/ropeway_run_output.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "core/mission/run_folder.hpp"
#include "ropeway/ropeway_output.hpp"
#include "ropeway/ropeway_simulation.hpp"

namespace covernet::core {

namespace {
void write_summary(const std::string& dir, const nlohmann::json& summary) {
  write_text_file(std::filesystem::path(dir) / "summary.json", summary.dump(2) + "\n");
}

std::string scores_line(const nlohmann::json& s) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "H1 %.4f  H2 %.4f  H3 %.4f  H4 %.4f  H5 %.4f", s.at("H1").get<double>(),
                s.at("H2").get<double>(), s.at("H3").get<double>(), s.at("H4").get<double>(),
                s.at("H5").get<double>());
  return buf;
}
}  // namespace

void run_ropeway_sim(const RopewayScenario& scenario, const SimulationOptions& options,
                     const std::string& out) {
  const auto wall_start = std::chrono::steady_clock::now();
  // Kills for good are simulated (the camera is lost); a restart or a freeze changes no result.
  const RopewaySimulationResult result = simulate_ropeway(scenario, options);

  std::string csv = coverage_csv_header();
  for (const CoverageRow& row : result.rows) csv += coverage_csv_row(row);
  const std::filesystem::path dir(out);
  write_text_file(dir / "coverage.csv", csv);
  write_text_file(dir / "coverage.json", result.coverage.dump(2) + "\n");
  const RunEnd run = simulated_run_end(result.run, scenario.dt, wall_start);
  const nlohmann::json summary = ropeway_summary_json(scenario, result.coverage, run);
  write_summary(out, summary);
  print_ropeway_summary(std::cout, summary, out);
}

void finish_ropeway_run(const RopewayScenario& scenario, const std::string& out, const RunEnd& run) {
  nlohmann::json coverage;
  try {
    coverage = nlohmann::json::parse(read_text_file(std::filesystem::path(out) / "coverage.json"));
  } catch (const std::exception& e) {
    throw StationOutputError(std::string("cannot read the ground station's coverage: ") + e.what());
  }
  const nlohmann::json summary = ropeway_summary_json(scenario, coverage, run);
  write_summary(out, summary);
  print_ropeway_summary(std::cout, summary, out);
}

void print_ropeway_summary(std::ostream& out, const nlohmann::json& s, const std::string& dir) {
  const nlohmann::json& c = s.at("coverage");
  out << "mission  " << s.at("scenario").get<std::string>() << " (ropeway, "
      << s.at("method").get<std::string>() << " plan, " << s.at("cameras").get<std::size_t>() << " cameras, "
      << s.at("schedule").get<std::string>() << "; " << s.at("mode").get<std::string>() << ", "
      << s.at("processes").get<std::uint64_t>() << " process"
      << (s.at("processes").get<std::uint64_t>() == 1 ? "" : "es") << ")\n";
  out << "points   " << s.at("monitoring_points").get<std::size_t>() << ", observations "
      << s.at("observations_delivered").get<std::uint64_t>() << " delivered of "
      << s.at("observations_made").get<std::uint64_t>() << " made\n";
  out << "coverage [0, " << c.at("horizon").get<double>() << " s]  " << scores_line(c.at("scores")) << "\n";
  for (const nlohmann::json& l : c.at("lost")) {
    out << "lost     " << l.at("camera").get<std::string>() << " at t = " << l.at("t").get<double>() << " s";
    if (l.contains("guard_latency_s")) {
      out << ", a neighbour guards its points " << l.at("guard_latency_s").get<double>() << " s later";
    }
    out << "\n";
  }
  if (c.contains("failure")) {
    const nlohmann::json& f = c.at("failure");
    for (const char* when : {"before", "after"}) {
      if (f.at(when).is_null()) continue;
      const nlohmann::json& w = f.at(when);
      char buf[120];
      std::snprintf(buf, sizeof buf, "%-6s   [%g, %g s]  ", when, w.at("from").get<double>(),
                    w.at("to").get<double>());
      out << buf << scores_line(w.at("scores"));
      std::snprintf(buf, sizeof buf, "  dead camera's points: min C_u %.4f\n",
                    w.at("dead_camera_points_min").get<double>());
      out << buf;
    }
  }
  char buf[200];
  std::snprintf(buf, sizeof buf, "time     sim end %.1f s, %llu steps executed, wall %.2f s%s\n",
                s.at("sim_end").get<double>(),
                static_cast<unsigned long long>(s.at("steps_executed").get<std::uint64_t>()),
                s.at("wall_s").get<double>(),
                s.at("reached_time_limit").get<bool>() ? " (stopped at time.limit)" : "");
  out << buf;
  if (const auto lag = s.find("schedule_lag"); lag != s.end()) {
    std::snprintf(buf, sizeof buf,
                  "pace     step lag p50 %.1f ms, p99 %.1f ms, max %.1f ms (a step is %.1f ms): %s\n",
                  lag->at("p50_ms").get<double>(), lag->at("p99_ms").get<double>(),
                  lag->at("max_ms").get<double>(), lag->at("step_wall_ms").get<double>(),
                  lag->at("kept_up").get<bool>() ? "kept up" : "fell behind (p99 over one step)");
    out << buf;
  }
  out << "files    " << dir << "/coverage.csv, " << dir << "/coverage.json, " << dir << "/summary.json\n";
}

}  // namespace covernet::core
