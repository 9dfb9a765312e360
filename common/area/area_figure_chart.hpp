#pragma once
// One figure of the paper's Figs. 9–11: the three policies' MSCR against sim
// time under one connection mode, step-interpolated, with reference lines at
// 0.5 and 0.85 and the same colour for a policy in every figure.

#include <string>
#include <vector>

#include "area/area_figure.hpp"
#include "core/plot/svg_chart.hpp"

namespace covernet::core {

// The colour the figures use for policy (a palette entry).
std::string policy_colour(SensingPolicy policy);

// Every curve starts at (0, 0) and is held at its last value up to the latest
// time of any curve in the figure. Throws std::out_of_range if a run is missing.
LineChart area_mscr_chart(const std::vector<AreaFigureRun>& runs, ConnectionMode mode);

}  // namespace covernet::core
