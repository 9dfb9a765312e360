#pragma once
// The threshold table of the area figure: for each (mode, policy) the sim time
// at which the MSCR first reached 0.5, 0.85 and 1.0, and the report counts, as
// CSV (empty cell: never reached) and as a Markdown table ("never").

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "area/area_figure.hpp"

namespace covernet::core {

struct AreaThresholdRow {
  AreaFigureCase which;
  std::optional<double> t_05;
  std::optional<double> t_085;
  std::optional<double> t_10;
  std::uint64_t generated = 0;
  std::uint64_t delivered = 0;
};

// One row per run, in the runs' order.
std::vector<AreaThresholdRow> area_threshold_rows(const std::vector<AreaFigureRun>& runs);

// Header "mode,policy,t_mscr_0.5,t_mscr_0.85,t_mscr_1.0,generated,delivered",
// then the rows, modes and policies spelt as in scenario files.
std::string area_thresholds_csv(const std::vector<AreaThresholdRow>& rows);
std::string area_thresholds_markdown(const std::vector<AreaThresholdRow>& rows);

// Seconds with at most three decimals and at least one ("352.5", "7539.0").
std::string format_seconds(double t);

}  // namespace covernet::core
