#pragma once
// The scatter mission's end of `covernet sim` and `covernet run`: run the
// in-process reference, or turn a finished distributed run (the ground
// station's scatter_run.csv plus the clock's counters) into the run folder,
// and print the drop table.

#include <ostream>
#include <string>
#include <vector>

#include "core/mission/run_end.hpp"
#include "launch/sim_options.hpp"
#include "scatter/scatter_summary.hpp"

namespace covernet::cli {

// `covernet sim` of a scatter scenario; returns the exit code.
int run_scatter_sim(const core::ScatterScenario& scenario, const SimOptions& options);

// After `covernet run` of a scatter scenario: reads <out>/scatter_run.csv,
// writes summary.json and scatter_map.svg, prints the table; returns the exit code.
int finish_scatter_run(const core::ScatterScenario& scenario, const std::string& out,
                       const core::RunEnd& end);

// One line per drop (sensor, drone, target, landed, delta, cumulative) and the totals.
void print_scatter_summary(std::ostream& out, const core::ScatterSummary& summary,
                           const std::vector<core::ScatterDrop>& drops, const std::string& dir);

}  // namespace covernet::cli
