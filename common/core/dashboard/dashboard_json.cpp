#include "core/dashboard/dashboard_json.hpp"

#include <cmath>

#include "core/step/agent_counters_json.hpp"

namespace covernet::core {

nlohmann::json xyz_json(const Vec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); }

nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

// "rejections" (per reason) only once something was rejected.
nlohmann::json counters_json(const AgentCounters& c) {
  nlohmann::json j = transfer_counters_json(c);
  j["expired"] = c.expired;
  if (!c.rejections.empty()) j["rejections"] = c.rejections;
  return j;
}

nlohmann::json segment_json(const MotionSegment& m) {
  return {
      {"t0", m.t_begin}, {"t1", finite_or_null(m.t_end)}, {"from", xyz_json(m.from)}, {"to", xyz_json(m.to)}};
}

}  // namespace covernet::core
