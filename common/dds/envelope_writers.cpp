#include "dds/envelope_writers.hpp"

#include <algorithm>

#include "dds/qos.hpp"
#include "dds/topic_names.hpp"

namespace covernet::dds {

EnvelopeWriters::EnvelopeWriters(const Participant& participant, std::chrono::milliseconds close_timeout)
    : participant_(participant), close_timeout_(close_timeout) {}

// One shared deadline: waiting close_timeout per writer would make a gateway
// with many peers linger for many timeouts at the end of a mission.
EnvelopeWriters::~EnvelopeWriters() { wait_for_acknowledgments(close_timeout_); }

bool EnvelopeWriters::wait_for_acknowledgments(std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  bool all = true;
  for (auto& [recipient, writer] : writers_) {
    const auto left = std::max(std::chrono::nanoseconds(0), deadline - std::chrono::steady_clock::now());
    all = writer.wait_for_acknowledgments(left) && all;
  }
  return all;
}

void EnvelopeWriters::write(const msg::Envelope& e) { writer_to(e.to()).write(e); }

void EnvelopeWriters::open(const std::vector<std::string>& recipients) {
  for (const std::string& r : recipients) writer_to(r);
}

Writer<msg::Envelope>& EnvelopeWriters::writer_to(const std::string& recipient) {
  if (auto it = writers_.find(recipient); it != writers_.end()) return it->second;
  // The destructor above already waited; the writer's own wait would only add to it.
  return writers_
      .try_emplace(recipient, participant_, topic::envelope_to(recipient), reliable_stream(),
                   std::chrono::milliseconds(0))
      .first->second;
}

}  // namespace covernet::dds
