#pragma once
// The first check of every envelope an agent takes from its inbox: who may
// send it each kind of payload (any participant can publish an envelope
// under any name, so the names are checked against the scenario's wiring),
// whether its kind belongs to this mission and whether its seq is plausible.

#include <optional>
#include <set>
#include <string>
#include <variant>

#include "core/step/messages.hpp"
#include "core/step/rejection.hpp"

namespace covernet::core {

struct EnvelopeScreen {
  // Who may send each kind; nullopt: anyone (a role that does not know its
  // peers), an empty set: nobody.
  using Senders = std::optional<std::set<std::string>>;
  Senders telemetry_from = std::set<std::string>{};
  Senders bundles_from = std::set<std::string>{};
  Senders acks_from = std::set<std::string>{};

  // The reason to reject `e` (core/step/rejection.hpp), or nullopt.
  std::optional<std::string> check(const Envelope& e) const {
    if (e.seq >= kMaxPlausibleEnvelopeSeq) return rejection::kImplausibleSeq;
    if (std::holds_alternative<Telemetry>(e.payload)) return from(telemetry_from, e);
    if (std::holds_alternative<BundleTransfer>(e.payload)) return from(bundles_from, e);
    if (std::holds_alternative<CustodyAck>(e.payload)) return from(acks_from, e);
    if (std::holds_alternative<AgentLost>(e.payload)) {
      if (e.from == kClockSender) return std::nullopt;
      return rejection::kUnknownSender;
    }
    return rejection::kWrongKind;  // scatter commands and drop reports
  }

 private:
  static std::optional<std::string> from(const Senders& allowed, const Envelope& e) {
    if (!allowed || allowed->count(e.from) != 0) return std::nullopt;
    return rejection::kUnknownSender;
  }
};

}  // namespace covernet::core
