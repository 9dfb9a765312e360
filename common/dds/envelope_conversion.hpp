#pragma once
// Conversions between the core's step messages and their IDL types. The only
// place that knows both; a sample that does not describe a valid core message
// is reported as an error, never half-converted.

#include <optional>
#include <string>

#include "core/step/agent.hpp"
#include "core/step/messages.hpp"

namespace covernet::msg {
class Envelope;
class AgentCounters;
}  // namespace covernet::msg

namespace covernet::dds {

msg::Envelope to_idl(const core::Envelope& envelope, std::uint64_t step);
// nullopt with `error` set when the sample is malformed (unknown body kind,
// a payload we cannot carry, non-finite times).
std::optional<core::Envelope> from_idl(const msg::Envelope& envelope, std::string& error);

msg::AgentCounters to_idl(const core::AgentCounters& counters);
core::AgentCounters from_idl(const msg::AgentCounters& counters);

}  // namespace covernet::dds
