#pragma once
// The scatter mission's end of `covernet sim` and `covernet run`: run the
// in-process reference, or turn a finished distributed run (the ground
// station's scatter_run.csv plus the clock's counters) into the run folder,
// and print the drop table.

#include <ostream>
#include <string>
#include <vector>

#include "core/mission/run_end.hpp"
#include "core/mission/simulation_options.hpp"
#include "scatter/scatter_summary.hpp"

namespace covernet::core {

// `covernet sim` of a scatter scenario into the emptied folder `out`.
void run_scatter_sim(const ScatterScenario& scenario, const SimulationOptions& options,
                     const std::string& out);

// After `covernet run` of a scatter scenario: reads <out>/scatter_run.csv,
// writes summary.json and scatter_map.svg, prints the table. Throws
// StationOutputError without a readable scatter_run.csv.
void finish_scatter_run(const ScatterScenario& scenario, const std::string& out, const RunEnd& end);

// One line per drop (sensor, drone, target, landed, delta, cumulative) and the totals.
void print_scatter_summary(std::ostream& out, const ScatterSummary& summary,
                           const std::vector<ScatterDrop>& drops, const std::string& dir);

}  // namespace covernet::core
