#pragma once
// Writes the scatter experiment's scatter.csv (one row per method and sensor
// count) and scatter.svg (cumulative realised delta against sensors, one
// curve per method with +-1 standard-error bars).

#include <filesystem>
#include <string>
#include <vector>

#include "core/plot/svg_chart.hpp"
#include "scatter/planner/scatter_experiment.hpp"

namespace covernet::core {

std::string scatter_csv(const ScatterResult& result);
// trials.csv: method,trial,sensors,cumulative_delta for every trial (exact
// to the last digit), so runs on the same seed can be compared pair by pair.
std::string scatter_trials_csv(const ScatterResult& result);
LineChart scatter_chart(const ScatterResult& result);

// Creates dir if missing; returns the files written (csv, trials csv, svg). Throws
// std::runtime_error if one cannot be written.
std::vector<std::filesystem::path> write_scatter_outputs(const std::filesystem::path& dir,
                                                         const ScatterResult& result);

}  // namespace covernet::core
