#pragma once
// The type-erased part of Reader<T>: entity lifetime, QoS, taking and waiting live
// here, compiled once, so the template stays a thin typed shell.

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>

#include "dds/participant_key.hpp"

namespace eprosima::fastdds::dds {
class DataReader;
class TopicDataType;
}  // namespace eprosima::fastdds::dds

namespace covernet::dds {

class Participant;
struct QosProfile;

namespace detail {
class ParticipantCore;
}

class UntypedReader {
 public:
  /// Creates (or reuses) the topic and a DataReader with `profile.reader`. Throws
  /// DdsError if the name lacks the covernet/ prefix or Fast DDS refuses.
  UntypedReader(const Participant& participant, std::string topic_name,
                std::unique_ptr<eprosima::fastdds::dds::TopicDataType> type, const QosProfile& profile);
  ~UntypedReader();

  UntypedReader(const UntypedReader&) = delete;
  UntypedReader& operator=(const UntypedReader&) = delete;

  /// Deserialises the next valid sample into `*sample` (an instance of the topic type);
  /// false when none is left. Lifecycle-only notifications are skipped.
  /// `writer`, if given, gets the participant whose writer wrote the sample.
  bool take_next(void* sample, ParticipantKey* writer = nullptr);
  /// True as soon as an untaken sample is available (immediately if one already is).
  bool wait_for_data(std::chrono::nanoseconds timeout);
  std::size_t matched_count() const;
  /// True once at least `writers` writers are matched.
  bool wait_for_matched(std::size_t writers, std::chrono::nanoseconds timeout);
  /// Samples the middleware reported as lost; non-zero on a reliable stream is a bug.
  std::size_t lost_count() const;
  const std::string& topic_name() const { return topic_name_; }

 private:
  std::shared_ptr<detail::ParticipantCore> core_;
  std::string topic_name_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace covernet::dds
