#pragma once
// What the clock vouches for an envelope with (docs/security.md#envelopes-vouched-by-the-clock):
// SHA-256 of the envelope's CDR bytes, as cdr_bytes.hpp encodes it. Sender
// and receiver both encode with covernet's own type support, so equal
// envelopes give equal digests, whatever the order they arrived in.

#include <array>
#include <cstdint>
#include <string_view>

#include "covernet.h"

namespace covernet::dds {

using EnvelopeDigest = std::array<std::uint8_t, 32>;

// Of bytes to_cdr_bytes(envelope) made (the sender has them already).
EnvelopeDigest digest_of_cdr(std::string_view cdr_bytes);
EnvelopeDigest envelope_digest(const msg::Envelope& envelope);

}  // namespace covernet::dds
