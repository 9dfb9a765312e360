#pragma once
// The map of a scatter mission (scatter_map.svg): the candidate grid, each
// drone's home, and per drop its target, its landing (numbered by sensor) and
// the line between them. Deterministic: same drops, byte-identical SVG.

#include <string>
#include <vector>

#include "scatter/planner/rbf_kernel.hpp"
#include "scatter/planner/scatter_drop.hpp"

namespace covernet::core {

std::string scatter_map_svg(const std::vector<ScatterPoint>& candidates,
                            const std::vector<ScatterPoint>& homes, const std::vector<ScatterDrop>& drops,
                            const std::string& title);

}  // namespace covernet::core
