#pragma once
// The ropeway mission's end of `covernet sim` and `covernet run`: run the
// in-process reference, or turn a finished distributed run (the ground
// station's coverage.csv and coverage.json plus the clock's counters) into
// summary.json, and print the coverage summary (final H1-H5, and before and
// after a lost camera).

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/mission/run_end.hpp"
#include "core/mission/simulation_options.hpp"
#include "ropeway/ropeway_scenario.hpp"

namespace covernet::core {

// `covernet sim` of a ropeway scenario into the emptied folder `out`.
void run_ropeway_sim(const RopewayScenario& scenario, const SimulationOptions& options,
                     const std::string& out);

// After `covernet run`: reads <out>/coverage.json, writes summary.json, prints.
// Throws StationOutputError without a readable coverage.json.
void finish_ropeway_run(const RopewayScenario& scenario, const std::string& out, const RunEnd& end);

void print_ropeway_summary(std::ostream& out, const nlohmann::json& summary, const std::string& dir);

}  // namespace covernet::core
