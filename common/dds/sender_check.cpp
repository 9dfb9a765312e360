#include "dds/sender_check.hpp"

#include "dds/detail/participant_core.hpp"
#include "dds/participant.hpp"

namespace covernet::dds {

SenderCheck::SenderCheck(const Participant& participant) : core_(participant.core()) {}

bool SenderCheck::genuine(const std::string& claimed, const ParticipantKey& writer) const {
  return core_->genuine(claimed, writer);
}

std::optional<bool> SenderCheck::genuine_now(const std::string& claimed, const ParticipantKey& writer) const {
  return core_->genuine_now(claimed, writer);
}

}  // namespace covernet::dds
