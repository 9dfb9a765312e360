#pragma once
// Writers of one message type, one per recipient, each on the recipient's own
// topic (topic::to(base, recipient)): a DDS reliable pair exists only between
// a sender and the recipients it actually writes to, so heartbeats and
// acknowledgements grow with the links in use, not with the square of the
// processes. A writer is made on the first sample to its recipient (or ahead,
// by open()); the topics are TRANSIENT_LOCAL, so a recipient that matches late
// still gets it.

#include <algorithm>
#include <chrono>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "dds/qos.hpp"
#include "dds/topic_names.hpp"
#include "dds/typed_writer.hpp"

namespace covernet::dds {

class Participant;

template <class T>
class RecipientWriters {
 public:
  // close_timeout: how long the destructor waits, for all writers together, for
  // acknowledgements (deleting a writer drops what is unacknowledged).
  RecipientWriters(const Participant& participant, std::string_view base_topic,
                   std::chrono::milliseconds close_timeout)
      : participant_(participant), base_topic_(base_topic), close_timeout_(close_timeout) {}
  // One shared deadline: waiting close_timeout per writer would make an agent
  // with many peers linger for many timeouts at the end of a mission.
  ~RecipientWriters() { wait_for_acknowledgments(close_timeout_); }
  RecipientWriters(const RecipientWriters&) = delete;
  RecipientWriters& operator=(const RecipientWriters&) = delete;

  // Throws DdsError as Writer::write does.
  void write(const std::string& recipient, const T& sample) { writer_to(recipient).write(sample); }
  // Makes the writers to these recipients now, so that discovery does not
  // delay the first sample on each link.
  void open(const std::vector<std::string>& recipients) {
    for (const std::string& r : recipients) writer_to(r);
  }
  std::size_t links() const { return writers_.size(); }
  // The recipients whose writer no reader is matched with yet.
  std::vector<std::string> unmatched() const {
    std::vector<std::string> out;
    for (const auto& [recipient, writer] : writers_) {
      if (writer.matched_count() == 0) out.push_back(recipient);
    }
    return out;
  }
  // True once every matched reader of every writer acknowledged everything.
  bool wait_for_acknowledgments(std::chrono::nanoseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    bool all = true;
    for (auto& [recipient, writer] : writers_) {
      const auto left = std::max(std::chrono::nanoseconds(0), deadline - std::chrono::steady_clock::now());
      all = writer.wait_for_acknowledgments(left) && all;
    }
    return all;
  }

 private:
  Writer<T>& writer_to(const std::string& recipient) {
    if (auto it = writers_.find(recipient); it != writers_.end()) return it->second;
    // The destructor above already waited; the writer's own wait would only add to it.
    return writers_
        .try_emplace(recipient, participant_, topic::to(base_topic_, recipient), reliable_stream(),
                     std::chrono::milliseconds(0))
        .first->second;
  }

  const Participant& participant_;
  std::string base_topic_;
  std::chrono::milliseconds close_timeout_;
  std::map<std::string, Writer<T>> writers_;
};

}  // namespace covernet::dds
