#pragma once
// The GUID prefix of a DDS participant: the first 12 bytes of every writer's
// GUID it owns, so a sample's writer tells which participant sent it.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace covernet::dds {

using ParticipantKey = std::array<std::uint8_t, 12>;

/// "01.0f.a3...": the dotted hex Fast DDS tools print for a GUID prefix.
std::string to_string(const ParticipantKey& key);
/// The inverse of to_string; throws std::invalid_argument naming the text.
ParticipantKey parse_participant_key(std::string_view dotted);

/// The prefix DDS Security's PKI-DH gives a participant asking for prefix
/// `candidate` with `certificate` (a Discovery Server's fixed prefix, which
/// its clients must name as the server will have it). Throws DdsError if the
/// certificate cannot be read.
ParticipantKey authenticated_prefix(const std::filesystem::path& certificate,
                                    const ParticipantKey& candidate);

}  // namespace covernet::dds
