#include "commands/figure_ropes_command.hpp"

#include <exception>
#include <iostream>
#include <memory>
#include <string>

#include "exit_codes.hpp"
#include "ropeway/planner/ropeway_figure.hpp"

namespace covernet::cli {

namespace {
struct FigureRopesOptions {
  std::string out;
  unsigned threads = 0;
};

int run_figure_ropes(const FigureRopesOptions& o) {
  const auto rows = core::run_ropeway_figure(o.threads);
  for (const auto& path : core::write_ropeway_figure(o.out, rows)) {
    if (path.extension() != ".json" && path.extension() != ".svg")
      std::cout << "wrote    " << path.string() << "\n";
  }
  std::cout << "plans    " << o.out << "/ropes-<map>-<method>-q<q>.{svg,json}\n\n"
            << core::ropeway_figure_markdown(rows);
  std::size_t broken = 0;
  for (const auto& r : rows) broken += r.report.violations.empty() ? 0 : 1;
  if (broken > 0) {
    std::cerr << "covernet figure ropes: " << broken
              << " plan(s) break a rope-placement constraint (docs/model.md#rope-placement)\n";
    return kExitFailure;
  }
  return kExitOk;
}
}  // namespace

void register_figure_ropes_command(CLI::App& figure, int& exit_code) {
  auto options = std::make_shared<FigureRopesOptions>();
  CLI::App* ropes =
      figure.add_subcommand("ropes", "Seed 001 Tables 2-3: proposed vs k-means rope placement on both maps");
  ropes->add_option("--out", options->out, "Folder to write tables, plans and maps to")->required();
  ropes->add_option("--threads", options->threads, "Worker threads (0: one per core)")->capture_default_str();
  ropes->callback([options, &exit_code] {
    try {
      exit_code = run_figure_ropes(*options);
    } catch (const std::exception& e) {
      std::cerr << "covernet figure ropes: " << e.what() << "\n";
      exit_code = kExitFailure;
    }
  });
}

}  // namespace covernet::cli
