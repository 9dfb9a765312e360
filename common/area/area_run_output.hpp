#pragma once
// The area mission's end of `covernet sim` and `covernet run`: run the
// in-process reference, or turn a finished distributed run (the ground
// station's mscr.csv plus the clock's counters) into the run folder, and
// print the summary.

#include <string>

#include "area/area_scenario.hpp"
#include "core/mission/run_end.hpp"
#include "core/mission/simulation_options.hpp"

namespace covernet::core {

// `covernet sim` of an area scenario into the new folder `out` (the caller's
// options carry the progress line, if any).
void run_area_sim(const AreaScenario& scenario, const SimulationOptions& options, const std::string& out,
                  bool quiet);

// After `covernet run`: reads <out>/mscr.csv, writes summary.json and
// mscr.svg, prints. Throws StationOutputError without a readable mscr.csv.
void finish_area_run(const AreaScenario& scenario, const std::string& out, const RunEnd& end);

}  // namespace covernet::core
