#pragma once
// The few lines a person reads at the end of a mission.

#include <ostream>
#include <string>

#include "area/mission_summary.hpp"

namespace covernet::cli {

void print_summary(std::ostream& out, const core::MissionSummary& summary, const std::string& dir);

}  // namespace covernet::cli
