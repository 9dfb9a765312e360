#pragma once
// The type-erased part of Writer<T>: entity lifetime, QoS and acknowledgements live
// here, compiled once, so the template stays a thin typed shell.

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>

namespace eprosima::fastdds::dds {
class DataWriter;
class TopicDataType;
}  // namespace eprosima::fastdds::dds

namespace covernet::dds {

class Participant;
struct QosProfile;

namespace detail {
class ParticipantCore;
}

class UntypedWriter {
 public:
  /// Creates (or reuses) the topic and a DataWriter with `profile.writer`. Throws
  /// DdsError if the name lacks the covernet/ prefix or Fast DDS refuses.
  UntypedWriter(const Participant& participant, std::string topic_name,
                std::unique_ptr<eprosima::fastdds::dds::TopicDataType> type, const QosProfile& profile,
                std::chrono::milliseconds close_ack_timeout);
  /// Waits up to close_ack_timeout for acknowledgements first: deleting a writer drops
  /// every sample a reader has not acknowledged yet.
  ~UntypedWriter();

  UntypedWriter(const UntypedWriter&) = delete;
  UntypedWriter& operator=(const UntypedWriter&) = delete;

  /// Queues one sample (a KEEP_ALL writer blocks while its history is full). Throws DdsError on
  /// failure, because a dropped sample on a reliable stream is a lost message.
  void write(const void* sample);
  /// True once every matched reader acknowledged every sample written so far.
  bool wait_for_acknowledgments(std::chrono::nanoseconds timeout);
  std::size_t matched_count() const;
  /// True once at least `readers` readers are matched.
  bool wait_for_matched(std::size_t readers, std::chrono::nanoseconds timeout);
  const std::string& topic_name() const { return topic_name_; }

 private:
  std::shared_ptr<detail::ParticipantCore> core_;
  std::string topic_name_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::chrono::milliseconds close_ack_timeout_;
};

}  // namespace covernet::dds
