#pragma once
// Writes the area figure's files: area-{full,mobile,fixed}.svg,
// area-thresholds.csv and .md, and one run folder per scenario (summary.json,
// mscr.csv, mscr.svg) named after it.

#include <filesystem>
#include <vector>

#include "area/area_figure.hpp"

namespace covernet::core {

// Creates dir if missing, empties each scenario's run folder first, and
// returns the top-level files written, figures first. Throws
// std::runtime_error if a file cannot be written.
std::vector<std::filesystem::path> write_area_figure(const std::filesystem::path& dir,
                                                     const std::vector<AreaFigureRun>& runs);

}  // namespace covernet::core
