#pragma once
// The JSON forms every mission's dashboard feed writes the same way: a
// position, a number JSON cannot hold (infinity), an agent's counters and its
// motion segment. One place, so the page's readers see one format.

#include <nlohmann/json.hpp>

#include "core/geometry/motion_segment.hpp"
#include "core/geometry/vec3.hpp"
#include "core/step/agent.hpp"

namespace covernet::core {

// [x, y, z]
nlohmann::json xyz_json(const Vec3& v);
// JSON has no infinity: an endless segment or a range-less link is null.
nlohmann::json finite_or_null(double v);
nlohmann::json counters_json(const AgentCounters& counters);
// {t0, t1 (null: endless), from, to}
nlohmann::json segment_json(const MotionSegment& segment);

}  // namespace covernet::core
