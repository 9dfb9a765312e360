#include "dds/untyped_reader.hpp"

#include <algorithm>
#include <utility>

#include <fastdds/rtps/common/InstanceHandle.h>
#include <spdlog/spdlog.h>
#include <fastdds/dds/core/status/BaseStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include "dds/detail/duration.hpp"
#include "dds/detail/participant_core.hpp"
#include "dds/detail/wait_for_count.hpp"
#include "dds/error.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"
#include "dds/topic_names.hpp"

namespace fdds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

namespace covernet::dds {

UntypedReader::UntypedReader(const Participant& participant, std::string topic_name,
                             std::unique_ptr<fdds::TopicDataType> type, const QosProfile& profile)
    : core_(participant.core()), topic_name_(std::move(topic_name)) {
  if (!topic::is_covernet_topic(topic_name_)) {
    throw DdsError("topic name '" + topic_name_ + "' must start with " + std::string(topic::prefix));
  }
  fdds::Topic& topic = core_->acquire_topic(topic_name_, std::move(type));
  reader_ = core_->subscriber().create_datareader(&topic, profile.reader);
  if (reader_ == nullptr) {
    core_->release_topic(topic_name_);
    throw DdsError("could not create reader on " + topic_name_ + " with QoS " + std::string(profile.name));
  }
}

UntypedReader::~UntypedReader() {
  if (core_->subscriber().delete_datareader(reader_) != ReturnCode::RETCODE_OK) {
    spdlog::warn("dds: could not delete reader on {}", topic_name_);
  }
  core_->release_topic(topic_name_);
}

bool UntypedReader::take_next(void* sample, ParticipantKey* writer) {
  fdds::SampleInfo info;
  for (;;) {
    const ReturnCode rc = reader_->take_next_sample(sample, &info);
    if (rc == ReturnCode::RETCODE_NO_DATA) return false;
    if (rc != ReturnCode::RETCODE_OK) {
      throw DdsError("take on " + topic_name_ + " failed with code " + std::to_string(rc()));
    }
    if (!info.valid_data) continue;  // an instance-state notification, no payload
    if (writer != nullptr) {
      const auto guid = eprosima::fastrtps::rtps::iHandle2GUID(info.publication_handle);
      std::copy(std::begin(guid.guidPrefix.value), std::end(guid.guidPrefix.value), writer->begin());
    }
    return true;
  }
}

bool UntypedReader::wait_for_data(std::chrono::nanoseconds timeout) {
  // Predicate-based (unread count > 0), so data that arrived before the call counts.
  return reader_->wait_for_unread_message(detail::to_duration(timeout));
}

std::size_t UntypedReader::matched_count() const {
  fdds::SubscriptionMatchedStatus status;
  reader_->get_subscription_matched_status(status);
  return static_cast<std::size_t>(status.current_count);
}

bool UntypedReader::wait_for_matched(std::size_t writers, std::chrono::nanoseconds timeout) {
  return detail::wait_for_count(*reader_, fdds::StatusMask::subscription_matched(), writers, timeout,
                                [this] { return matched_count(); });
}

std::size_t UntypedReader::lost_count() const {
  fdds::SampleLostStatus status;
  reader_->get_sample_lost_status(status);
  return static_cast<std::size_t>(status.total_count);
}

}  // namespace covernet::dds
