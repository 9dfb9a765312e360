#pragma once
// The area mission's end of `covernet sim` and `covernet run`: run the
// in-process reference, or turn a finished distributed run (the ground
// station's mscr.csv plus the clock's counters) into the run folder, and
// print the summary.

#include <string>

#include "area/area_scenario.hpp"
#include "core/mission/run_end.hpp"
#include "launch/sim_options.hpp"

namespace covernet::cli {

// `covernet sim` of an area scenario; returns the exit code.
int run_area_sim(const core::AreaScenario& scenario, const SimOptions& options);

// After `covernet run`: reads <out>/mscr.csv, writes summary.json and
// mscr.svg, prints; returns the exit code.
int finish_area_run(const core::AreaScenario& scenario, const std::string& out, const core::RunEnd& end);

}  // namespace covernet::cli
