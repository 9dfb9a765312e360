#pragma once
// Every covernet topic name, in one place. All names start with "covernet/" (docs/model.md#stable-interfaces)
// so that covernet traffic is recognisable in a shared DDS domain; Writer and Reader
// refuse names without the prefix.

#include <string>
#include <string_view>

namespace covernet::dds::topic {

inline constexpr std::string_view prefix = "covernet/";

inline constexpr std::string_view telemetry = "covernet/telemetry";
inline constexpr std::string_view sensing_report = "covernet/sensing_report";
inline constexpr std::string_view camera_observation = "covernet/camera_observation";
inline constexpr std::string_view scatter_command = "covernet/scatter_command";
inline constexpr std::string_view drop_report = "covernet/drop_report";
inline constexpr std::string_view bundle = "covernet/bundle";
inline constexpr std::string_view custody_ack = "covernet/custody_ack";
/// Every agent-to-agent message of a lockstep step (telemetry, bundles, custody acks)
/// goes on its recipient's topic, envelope_to(recipient): only agents that exchange
/// envelopes are matched, so reliability traffic follows the links in use.
inline constexpr std::string_view envelope = "covernet/envelope";
/// The clock's ticks, each on the topic of an agent it wakes (clock_tick_to): an agent
/// that takes no part in a step is not woken by it.
inline constexpr std::string_view clock_tick = "covernet/clock_tick";
inline constexpr std::string_view step_done = "covernet/step_done";
inline constexpr std::string_view mscr_status = "covernet/mscr_status";
inline constexpr std::string_view coverage_status = "covernet/coverage_status";
inline constexpr std::string_view link_status = "covernet/link_status";
/// One sample per agent process; its writer's DDS liveliness says the process is alive.
inline constexpr std::string_view agent_alive = "covernet/agent_alive";
/// Diagnostics only: the probe processes and DDS-layer tests use it.
inline constexpr std::string_view probe = "covernet/probe";

/// The per-recipient topic of a base topic: "<base>/<recipient>".
inline std::string to(std::string_view base, std::string_view recipient) {
  return std::string(base) + "/" + std::string(recipient);
}
/// The topic of the envelopes addressed to `recipient`: "covernet/envelope/<recipient>".
inline std::string envelope_to(std::string_view recipient) { return to(envelope, recipient); }
/// The topic of the clock's ticks to `agent`: "covernet/clock_tick/<agent>".
inline std::string clock_tick_to(std::string_view agent) { return to(clock_tick, agent); }

/// True if `name` is a legal covernet topic name (prefix plus a non-empty rest).
constexpr bool is_covernet_topic(std::string_view name) noexcept {
  return name.size() > prefix.size() && name.substr(0, prefix.size()) == prefix;
}

}  // namespace covernet::dds::topic
