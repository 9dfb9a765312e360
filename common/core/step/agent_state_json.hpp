#pragma once
// JSON forms of what agents save as their state after each step. Doubles are
// kept as their 64-bit patterns: JSON has no infinity (an endless hover ends
// at +inf) and a restarted agent must resume with exactly the same numbers.

#include <bit>
#include <cstdint>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "core/geometry/motion_segment.hpp"
#include "core/geometry/vec3.hpp"

namespace covernet::core::state_json {

inline nlohmann::json number(double v) { return std::bit_cast<std::uint64_t>(v); }
inline double number(const nlohmann::json& j) { return std::bit_cast<double>(j.get<std::uint64_t>()); }

inline nlohmann::json point(Vec3 v) { return {number(v.x), number(v.y), number(v.z)}; }
inline Vec3 point(const nlohmann::json& j) { return {number(j.at(0)), number(j.at(1)), number(j.at(2))}; }

inline nlohmann::json segment(const MotionSegment& s) {
  return {{"t_begin", number(s.t_begin)},
          {"t_end", number(s.t_end)},
          {"from", point(s.from)},
          {"to", point(s.to)}};
}
inline MotionSegment segment(const nlohmann::json& j) {
  return {number(j.at("t_begin")), number(j.at("t_end")), point(j.at("from")), point(j.at("to"))};
}

// Parses an agent's saved state; throws std::runtime_error naming the agent
// if it is not what this build writes.
inline nlohmann::json parse(const std::string& agent, const std::string& text) {
  try {
    nlohmann::json j = nlohmann::json::parse(text);
    if (!j.is_object() || !j.contains("step")) throw std::runtime_error("no step");
    return j;
  } catch (const std::exception& e) {
    throw std::runtime_error(agent + ": saved agent state in its store is unreadable (" + e.what() + ")");
  }
}

}  // namespace covernet::core::state_json
