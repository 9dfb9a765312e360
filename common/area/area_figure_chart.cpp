#include "area/area_figure_chart.hpp"

#include <algorithm>

namespace covernet::core {

std::string policy_colour(SensingPolicy policy) {
  const auto& palette = chart_palette();
  switch (policy) {
    case SensingPolicy::xy_sweep:
      return palette[0];
    case SensingPolicy::eddy_sweep:
      return palette[1];
    case SensingPolicy::bfs:
      return palette[2];
  }
  return palette[3];
}

LineChart area_mscr_chart(const std::vector<AreaFigureRun>& runs, ConnectionMode mode) {
  double end = 0.0;
  for (SensingPolicy policy : area_figure_policies()) {
    const auto& rows = find_run(runs, mode, policy).result.timeline.rows();
    if (!rows.empty()) end = std::max(end, rows.back().t);
  }

  LineChart chart;
  chart.title = "MSCR, " + display_name(mode);
  chart.x_label = "sim time [s]";
  chart.y_label = "MSCR";
  chart.x_range.min = 0.0;
  chart.y_range = AxisRange{0.0, 1.0};
  chart.legend = LegendPosition::bottom_right;
  for (SensingPolicy policy : area_figure_policies()) {
    std::vector<double> t{0.0};
    std::vector<double> q{0.0};
    for (const MscrRow& row : find_run(runs, mode, policy).result.timeline.rows()) {
      t.push_back(row.t);
      q.push_back(row.mscr);
    }
    if (t.back() < end) {
      t.push_back(end);
      q.push_back(q.back());
    }
    Series& s = chart.add_series(display_name(policy), std::move(t), std::move(q), Interpolation::step);
    s.colour = policy_colour(policy);
  }
  chart.add_reference_line(0.5, "0.5");
  chart.add_reference_line(0.85, "0.85");
  return chart;
}

}  // namespace covernet::core
