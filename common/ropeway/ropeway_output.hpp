#pragma once
// What a ropeway mission leaves in its run folder, built the same way by
// `covernet sim` and by the ground station process of `covernet run`:
// coverage.csv (t,h1..h5,observations: one row per step in which observations
// arrived, H over [0, t]), coverage.json (final C_u per point with its quota,
// H1..H5 over [0, T], the cameras lost, and for the first loss coverage before
// and after it, including the dead camera's merged points' members), and
// summary.json (those plus the run's counters and times). Only mode,
// processes and wall_s in summary.json differ between a lockstep run and sim.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/mission/run_end.hpp"
#include "core/step/agent.hpp"
#include "ropeway/ropeway_scenario.hpp"
#include "ropeway/ropeway_station_agent.hpp"

namespace covernet::core {

std::string coverage_csv_header();
std::string coverage_csv_row(const CoverageRow& row);

// The monitoring points of the merged points at both ends of `camera`'s rope, ascending.
std::vector<std::size_t> points_watched_by(const RopewayScenario& scenario, const std::string& camera);

nlohmann::json coverage_json(const RopewayScenario& scenario, const RopewayStationAgent& station);

nlohmann::json ropeway_summary_json(const RopewayScenario& scenario, const nlohmann::json& coverage,
                                    const RunEnd& run);

}  // namespace covernet::core
