#pragma once
// An agent's envelope writers: each envelope goes on the topic of its
// recipient (topic::envelope_to), so an SN is matched with its GN and with no
// other agent (see RecipientWriters and docs/architecture.md, "Topics").

#include <chrono>

#include "covernet.h"
#include "dds/recipient_writers.hpp"
#include "dds/topic_names.hpp"

namespace covernet::dds {

class EnvelopeWriters : public RecipientWriters<msg::Envelope> {
 public:
  EnvelopeWriters(const Participant& participant, std::chrono::milliseconds close_timeout)
      : RecipientWriters(participant, topic::envelope, close_timeout) {}
  // Publishes `e` on the topic of e.to().
  void write(const msg::Envelope& e) { RecipientWriters::write(e.to(), e); }
};

}  // namespace covernet::dds
