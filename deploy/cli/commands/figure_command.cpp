#include "commands/figure_command.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <system_error>

#include "area/area_figure.hpp"
#include "area/area_figure_output.hpp"
#include "area/area_shape.hpp"
#include "area/area_thresholds.hpp"
#include "commands/figure_ropes_command.hpp"
#include "exit_codes.hpp"

namespace covernet::cli {

namespace {
struct FigureOptions {
  std::string out;
  std::string scenarios_dir;
};

// The folder holding the shipped scenario files: --scenarios-dir if given,
// else <dir of this executable>/../../deploy/scenarios (running from build/bin).
std::filesystem::path scenarios_dir(const std::string& given) {
  if (!given.empty()) return given;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "deploy/scenarios";
  return (exe.parent_path() / ".." / ".." / "deploy" / "scenarios").lexically_normal();
}

int run_figure_area(const FigureOptions& o) {
  const std::filesystem::path dir = scenarios_dir(o.scenarios_dir);
  if (!std::filesystem::is_directory(dir)) {
    std::cerr << "covernet figure area: scenario folder not found: " << dir.string()
              << (o.scenarios_dir.empty() ? " (looked next to the executable; pass --scenarios-dir)" : "")
              << "\n";
    return kExitBadInput;
  }
  std::vector<core::AreaFigureScenario> scenarios;
  try {
    scenarios = core::load_area_figure_scenarios(dir);
  } catch (const core::AreaFigureError& e) {
    std::cerr << "covernet figure area: " << e.what() << "\n";
    return kExitBadInput;
  }

  std::size_t done = 0;
  const auto runs = core::run_area_figure(scenarios, [&](const core::AreaFigureRun& run) {
    const core::MissionSummary& s = run.result.summary;
    std::printf("[%zu/%zu] %-17s t_1.0 %10s  wall %.2f s\n", ++done, scenarios.size(), run.name.c_str(),
                s.t_mscr_10 ? (core::format_seconds(*s.t_mscr_10) + " s").c_str() : "never", s.wall_s);
    std::fflush(stdout);
  });

  for (const auto& path : core::write_area_figure(o.out, runs)) {
    std::cout << "wrote    " << path.string() << "\n";
  }
  std::cout << "runs     " << o.out << "/area-<policy>-<mode>/\n";

  const auto findings = core::check_area_shape(runs);
  std::size_t holding = 0;
  for (const auto& f : findings) holding += f.holds ? 1 : 0;
  std::cout << "shape    " << holding << " of " << findings.size()
            << " claims of the paper's Figs. 9-11 hold (docs/reproduction.md)\n";
  for (const auto& f : findings) {
    std::cout << (f.holds ? "  ok    " : "  FAIL  ") << f.claim << ": " << f.detail << "\n";
  }
  return kExitOk;
}
}  // namespace

void register_figure_command(CLI::App& app, int& exit_code) {
  CLI::App* figure = app.add_subcommand("figure", "Reproduce a figure of the paper");
  figure->require_subcommand(1);

  auto options = std::make_shared<FigureOptions>();
  CLI::App* area =
      figure->add_subcommand("area", "Figs. 9-11: MSCR of XY, Eddy and BFS under the three connection modes");
  area->add_option("--out", options->out, "Folder to write the figures and run folders to")->required();
  area->add_option("--scenarios-dir", options->scenarios_dir,
                   "Folder with area-<policy>-<mode>.yaml (default: "
                   "<folder of this binary>/../../deploy/scenarios, right for build/bin)");
  area->callback([options, &exit_code] { exit_code = run_figure_area(*options); });
  register_figure_ropes_command(*figure, exit_code);
}

}  // namespace covernet::cli
