#pragma once
// The expected shape of the paper's Figs. 9–11
// (docs/reproduction.md#comparison-with-the-papers-expected-shape), checked on the nine
// area runs with every claim made precise and computed from the timelines.
// A threshold never reached counts as reached at +infinity.

#include <string>
#include <vector>

#include "area/area_figure.hpp"

namespace covernet::core {

struct AreaShapeFinding {
  std::string claim;  // what was checked, with the connection mode or policy
  bool holds = false;
  std::string detail;  // the numbers the verdict rests on
};

// "About the same time": XY's and Eddy's t_1.0 differ by at most this share
// of the later one.
inline constexpr double kSweepFinishTolerance = 0.05;

// Per mode: BFS reaches 0.5 first; BFS is still first at 0.85 and then needs
// longer than either sweep from 0.85 to 1.0; BFS reaches 1.0 last; XY and
// Eddy reach 1.0 within kSweepFinishTolerance; Eddy reaches 0.5 before XY and
// its MSCR is above XY's on average over the middle phase, from the first
// sweep's t_0.5 to the first sweep's t_0.85. Per policy: both intermittent
// modes reach 0.5 and 1.0 no earlier than full-connected; fixed-intermittent
// reaches 0.5 and 1.0 last of the three modes. Throws std::out_of_range if a
// run is missing.
std::vector<AreaShapeFinding> check_area_shape(const std::vector<AreaFigureRun>& runs);

// The MSCR at sim time t: the last row at or before t, 0 before the first.
double mscr_at(const MscrTimeline& timeline, double t);

struct StepComparison {
  double mean_difference = 0.0;     // time average of a(t) - b(t) over [from, to]
  double share_a_at_least_b = 0.0;  // share of [from, to] where a(t) >= b(t)
};
// Compares two MSCR step functions over [from, to]; requires from < to.
StepComparison compare_mscr(const MscrTimeline& a, const MscrTimeline& b, double from, double to);

}  // namespace covernet::core
