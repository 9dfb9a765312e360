#include "scatter/planner/scatter_output.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "core/io/atomic_file.hpp"

namespace covernet::core {

namespace {
std::string fixed(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6f", v);
  return buffer;
}
}  // namespace

std::string scatter_csv(const ScatterResult& result) {
  std::string out = "method,sensors,mean_cumulative_delta,sem,paired_diff_vs_mi,paired_sem_vs_mi\n";
  for (const auto& r : result.rows) {
    out += to_string(r.method) + "," + std::to_string(r.sensors) + "," + fixed(r.mean) + "," + fixed(r.sem) +
           "," + fixed(r.paired_diff_vs_mi) + "," + fixed(r.paired_sem_vs_mi) + "\n";
  }
  return out;
}

std::string scatter_trials_csv(const ScatterResult& result) {
  std::string out = "method,trial,sensors,cumulative_delta\n";
  const auto s = static_cast<std::size_t>(result.config.sensors);
  char value[64];
  for (std::size_t m = 0; m < result.cumulative.size(); ++m) {
    const std::string method = to_string(kScatterMethods[m]) + ",";
    for (std::size_t i = 0; i < result.cumulative[m].size(); ++i) {
      std::snprintf(value, sizeof value, "%.17g", result.cumulative[m][i]);
      out += method + std::to_string(i / s) + "," + std::to_string(i % s + 1) + "," + value + "\n";
    }
  }
  return out;
}

LineChart scatter_chart(const ScatterResult& result) {
  const auto& c = result.config;
  LineChart chart;
  char title[160];
  std::snprintf(title, sizeof title, "Cumulative realised delta, (alpha_x, alpha_y) = (%g, %g), %d trials",
                c.alpha_x, c.alpha_y, c.trials);
  chart.title = title;
  chart.x_label = "number of sensors";
  chart.y_label = "cumulative delta (mean +- 1 s.e.)";
  chart.legend = LegendPosition::bottom_right;
  const char* names[] = {"SMI (proposed)", "MI greedy (Krause 2008)", "random"};
  for (std::size_t m = 0; m < std::size(kScatterMethods); ++m) {
    std::vector<double> x;
    std::vector<double> y;
    std::vector<ErrorBar> e;
    for (const auto& r : result.rows) {
      if (r.method != kScatterMethods[m]) continue;
      x.push_back(r.sensors);
      y.push_back(r.mean);
      e.push_back({r.mean - r.sem, r.mean + r.sem});
    }
    Series& s = chart.add_series(names[m], x, y);
    s.markers = true;
    s.errors = e;
  }
  return chart;
}

std::vector<std::filesystem::path> write_scatter_outputs(const std::filesystem::path& dir,
                                                         const ScatterResult& result) {
  std::filesystem::create_directories(dir);
  const auto csv = dir / "scatter.csv";
  write_file_atomically(csv, scatter_csv(result));
  const auto trials = dir / "trials.csv";
  write_file_atomically(trials, scatter_trials_csv(result));
  const auto svg = dir / "scatter.svg";
  scatter_chart(result).save_svg(svg.string());
  return {csv, trials, svg};
}

}  // namespace covernet::core
