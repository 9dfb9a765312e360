#include "area/area_shape.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>

#include "area/area_thresholds.hpp"

namespace covernet::core {

double mscr_at(const MscrTimeline& timeline, double t) {
  double q = 0.0;
  for (const MscrRow& row : timeline.rows()) {
    if (row.t > t) break;
    q = row.mscr;
  }
  return q;
}

StepComparison compare_mscr(const MscrTimeline& a, const MscrTimeline& b, double from, double to) {
  if (!(from < to)) throw std::invalid_argument("compare_mscr: empty interval");
  std::vector<double> cuts{from, to};
  for (const MscrTimeline* tl : {&a, &b}) {
    for (const MscrRow& row : tl->rows()) {
      if (row.t > from && row.t < to) cuts.push_back(row.t);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  double integral = 0.0;
  double at_least = 0.0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double width = cuts[i + 1] - cuts[i];
    const double d = mscr_at(a, cuts[i]) - mscr_at(b, cuts[i]);
    integral += d * width;
    if (d >= -1e-12) at_least += width;
  }
  return {integral / (to - from), at_least / (to - from)};
}

namespace {
constexpr double kNever = std::numeric_limits<double>::infinity();

double or_never(const std::optional<double>& t) { return t ? *t : kNever; }

std::string secs(double t) { return std::isinf(t) ? "never" : format_seconds(t) + " s"; }

struct Times {
  double t05, t085, t10;
};

Times times(const AreaFigureRun& run) {
  const MissionSummary& s = run.result.summary;
  return {or_never(s.t_mscr_05), or_never(s.t_mscr_085), or_never(s.t_mscr_10)};
}

std::string fmt(const char* format, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

void check_mode(const std::vector<AreaFigureRun>& runs, ConnectionMode mode,
                std::vector<AreaShapeFinding>& out) {
  const AreaFigureRun& xy_run = find_run(runs, mode, SensingPolicy::xy_sweep);
  const AreaFigureRun& eddy_run = find_run(runs, mode, SensingPolicy::eddy_sweep);
  const Times x = times(xy_run);
  const Times e = times(eddy_run);
  const Times b = times(find_run(runs, mode, SensingPolicy::bfs));
  const std::string m = short_name(mode) + ": ";
  const auto each = [&](double Times::*field) {
    return "BFS " + secs(b.*field) + ", Eddy " + secs(e.*field) + ", XY " + secs(x.*field);
  };

  out.push_back({m + "BFS reaches 0.5 first", b.t05 < std::min(x.t05, e.t05), "t_0.5: " + each(&Times::t05)});

  const double tail_b = b.t10 - b.t085;
  const double tail_sweeps = std::max(x.t10 - x.t085, e.t10 - e.t085);
  out.push_back({m + "BFS is first at 0.85, then slowest from 0.85 to 1.0",
                 b.t085 < std::min(x.t085, e.t085) && tail_b > tail_sweeps,
                 "t_0.85: " + each(&Times::t085) + "; t_1.0 - t_0.85: BFS " + secs(tail_b) +
                     ", slower sweep " + secs(tail_sweeps)});

  out.push_back({m + "BFS reaches 1.0 last", b.t10 > std::max(x.t10, e.t10), "t_1.0: " + each(&Times::t10)});

  const double gap = std::abs(x.t10 - e.t10) / std::max(x.t10, e.t10);
  out.push_back(
      {m + "XY and Eddy reach 1.0 within 5 %", gap <= kSweepFinishTolerance,
       "t_1.0: Eddy " + secs(e.t10) + ", XY " + secs(x.t10) + "; gap " + fmt("%.2f %%", 100.0 * gap)});

  const double from = std::min(x.t05, e.t05);
  const double to = std::min(x.t085, e.t085);
  AreaShapeFinding middle{m + "Eddy above XY in the middle phase", false,
                          "t_0.5: Eddy " + secs(e.t05) + ", XY " + secs(x.t05)};
  if (std::isfinite(from) && std::isfinite(to) && from < to) {
    const StepComparison c = compare_mscr(eddy_run.result.timeline, xy_run.result.timeline, from, to);
    middle.holds = e.t05 < x.t05 && c.mean_difference > 0.0;
    middle.detail += "; over [" + secs(from) + ", " + secs(to) + "] mean Q_Eddy - Q_XY " +
                     fmt("%+.4f", c.mean_difference) + ", Eddy >= XY " +
                     fmt("%.1f %%", 100.0 * c.share_a_at_least_b) + " of the time";
  } else {
    middle.detail += "; no middle phase (the sweeps never reach 0.5 or 0.85)";
  }
  out.push_back(middle);
}

void check_policy(const std::vector<AreaFigureRun>& runs, SensingPolicy policy,
                  std::vector<AreaShapeFinding>& out) {
  const Times full = times(find_run(runs, ConnectionMode::full_fixed, policy));
  const Times mobile = times(find_run(runs, ConnectionMode::mobile_intermittent, policy));
  const Times fixed = times(find_run(runs, ConnectionMode::fixed_intermittent, policy));
  const std::string p = display_name(policy) + ": ";
  const auto each = [&](double Times::*field) {
    return "full " + secs(full.*field) + ", mobile " + secs(mobile.*field) + ", fixed " + secs(fixed.*field);
  };
  const std::string detail = "t_0.5: " + each(&Times::t05) + "; t_1.0: " + each(&Times::t10);

  out.push_back(
      {p + "both intermittent modes reach 0.5 and 1.0 no earlier than full",
       mobile.t05 >= full.t05 && fixed.t05 >= full.t05 && mobile.t10 >= full.t10 && fixed.t10 >= full.t10,
       detail});
  out.push_back({p + "fixed-intermittent reaches 0.5 and 1.0 last",
                 fixed.t05 > std::max(full.t05, mobile.t05) && fixed.t10 > std::max(full.t10, mobile.t10),
                 detail});
}
}  // namespace

std::vector<AreaShapeFinding> check_area_shape(const std::vector<AreaFigureRun>& runs) {
  std::vector<AreaShapeFinding> out;
  for (ConnectionMode mode : area_figure_modes()) check_mode(runs, mode, out);
  for (SensingPolicy policy : area_figure_policies()) check_policy(runs, policy, out);
  return out;
}

}  // namespace covernet::core
