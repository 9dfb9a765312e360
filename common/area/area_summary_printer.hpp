#pragma once
// The few lines a person reads at the end of an area mission.

#include <ostream>
#include <string>

#include "area/mission_summary.hpp"

namespace covernet::core {

void print_area_summary(std::ostream& out, const MissionSummary& summary, const std::string& dir);

}  // namespace covernet::core
