#pragma once
// experiment.svg: on top the MSCR curve of every setting (its first repeat),
// below the delay of t_mscr_0.5 and t_mscr_1.0 against the baseline, over the
// swept value (or the setting's number when the sweep is not one numeric key).

#include <string>
#include <vector>

#include "area/experiment_table.hpp"
#include "core/mscr/mscr_timeline.hpp"

namespace covernet::core {

struct ExperimentAxis {
  std::string label;      // x label of the delay chart
  std::vector<double> x;  // one per setting
};

// The delay chart's x axis: the values of the single swept key if they are
// all numbers, else the settings' indices 0, 1, ...
ExperimentAxis experiment_axis(const std::vector<std::string>& keys,
                               const std::vector<std::vector<std::string>>& values_per_setting);

// Throws std::invalid_argument unless there is one curve and one x per row.
std::string experiment_svg(const std::vector<SettingResult>& rows, const std::vector<MscrTimeline>& curves,
                           const ExperimentAxis& axis, const std::string& title);

}  // namespace covernet::core
