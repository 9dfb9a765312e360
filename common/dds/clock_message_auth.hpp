#pragma once
// Signs and checks the lockstep clock's messages without DDS Security: a
// tick carries the HMAC of its fields under the key of the agent it is
// addressed to, a step report the HMAC under its source's key. The MAC is
// over a canonical encoding of the fields (not the CDR bytes), so it does not
// depend on how a DDS implementation serialises them.

#include <string>
#include <string_view>

#include "covernet.h"
#include "dds/mac_key.hpp"

namespace covernet::dds {

// Every field but the MAC, with the recipient, length-prefixed and big-endian.
std::string canonical_bytes(const msg::ClockTick& tick, std::string_view recipient);
std::string canonical_bytes(const msg::StepDone& report);

void sign(msg::ClockTick& tick, std::string_view recipient, const MacKey& recipient_key);
bool verify(const msg::ClockTick& tick, std::string_view recipient, const MacKey& recipient_key);
void sign(msg::StepDone& report, const MacKey& source_key);
bool verify(const msg::StepDone& report, const MacKey& source_key);

}  // namespace covernet::dds
