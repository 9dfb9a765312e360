#pragma once
// Whether the sender a sample claims (Envelope.from, StepDone.source, "clock"
// for a tick) is the participant that wrote it. Secure mode: the writer's GUID
// prefix starts with what PKI-DH derives from the claimed process's certificate
// subject, so nothing the sender asserts is trusted. Plain mode: the writer's
// participant announced participant_name_for(claimed) in discovery (any
// participant can announce any name: docs/security.md, "Threat model").

#include <memory>
#include <optional>
#include <string>

#include "dds/participant_key.hpp"

namespace covernet::dds {

class Participant;

namespace detail {
class ParticipantCore;
}

class SenderCheck {
 public:
  explicit SenderCheck(const Participant& participant);
  /// True if `writer` may speak as process `claimed`.
  bool genuine(const std::string& claimed, const ParticipantKey& writer) const;
  /// The same without waiting: nullopt while plain-mode discovery has not
  /// reported `writer`'s participant yet (its samples can come first).
  std::optional<bool> genuine_now(const std::string& claimed, const ParticipantKey& writer) const;

 private:
  std::shared_ptr<detail::ParticipantCore> core_;
};

}  // namespace covernet::dds
