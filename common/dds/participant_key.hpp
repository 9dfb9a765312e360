#pragma once
// The GUID prefix of a DDS participant: the first 12 bytes of every writer's
// GUID it owns, so a sample's writer tells which participant sent it.

#include <array>
#include <cstdint>
#include <string>

namespace covernet::dds {

using ParticipantKey = std::array<std::uint8_t, 12>;

/// "01.0f.a3...": the dotted hex Fast DDS tools print for a GUID prefix.
std::string to_string(const ParticipantKey& key);
}  // namespace covernet::dds
