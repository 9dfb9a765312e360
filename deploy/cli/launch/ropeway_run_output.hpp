#pragma once
// The ropeway mission's end of `covernet sim` and `covernet run`: run the
// in-process reference, or turn a finished distributed run (the ground
// station's coverage.csv and coverage.json plus the clock's counters) into
// summary.json, and print the coverage summary (final H1-H5, and before and
// after a lost camera).

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "launch/sim_options.hpp"
#include "ropeway/ropeway_output.hpp"

namespace covernet::cli {

// `covernet sim` of a ropeway scenario; returns the exit code.
int run_ropeway_sim(const core::RopewayScenario& scenario, const SimOptions& options);

// After `covernet run`: reads <out>/coverage.json, writes summary.json, prints; returns the exit code.
int finish_ropeway_run(const core::RopewayScenario& scenario, const std::string& out,
                       const core::RunEnd& end);

void print_ropeway_summary(std::ostream& out, const nlohmann::json& summary, const std::string& dir);

}  // namespace covernet::cli
