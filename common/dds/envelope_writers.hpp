#pragma once
// An agent's envelope writers, one per recipient on the recipient's own topic
// (topic::envelope_to): a DDS reliable pair exists only where envelopes flow,
// so heartbeats and acknowledgements grow with the links in use, not with the
// square of the agents. A writer is made on the first envelope to its
// recipient; the topic is TRANSIENT_LOCAL, so the recipient's reader still gets
// what was written before the two matched.

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "covernet.h"
#include "dds/typed_writer.hpp"

namespace covernet::dds {

class Participant;

class EnvelopeWriters {
 public:
  // close_timeout: how long the destructor waits, for all writers together, for
  // acknowledgements (deleting a writer drops what is unacknowledged).
  EnvelopeWriters(const Participant& participant, std::chrono::milliseconds close_timeout);
  ~EnvelopeWriters();
  EnvelopeWriters(const EnvelopeWriters&) = delete;
  EnvelopeWriters& operator=(const EnvelopeWriters&) = delete;

  // Publishes `e` on the topic of e.to(). Throws DdsError as Writer::write does.
  void write(const msg::Envelope& e);
  // Makes the writers to these recipients now, so that discovery does not
  // delay the first envelope on each link.
  void open(const std::vector<std::string>& recipients);
  std::size_t links() const { return writers_.size(); }
  // True once every matched reader of every writer acknowledged everything.
  bool wait_for_acknowledgments(std::chrono::nanoseconds timeout);

 private:
  Writer<msg::Envelope>& writer_to(const std::string& recipient);

  const Participant& participant_;
  std::chrono::milliseconds close_timeout_;
  std::map<std::string, Writer<msg::Envelope>> writers_;
};

}  // namespace covernet::dds
