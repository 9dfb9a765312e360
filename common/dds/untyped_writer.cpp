#include "dds/untyped_writer.hpp"

#include <utility>

#include <spdlog/spdlog.h>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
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

UntypedWriter::UntypedWriter(const Participant& participant, std::string topic_name,
                             std::unique_ptr<fdds::TopicDataType> type, const QosProfile& profile,
                             std::chrono::milliseconds close_ack_timeout)
    : core_(participant.core()), topic_name_(std::move(topic_name)), close_ack_timeout_(close_ack_timeout) {
  if (!topic::is_covernet_topic(topic_name_)) {
    throw DdsError("topic name '" + topic_name_ + "' must start with " + std::string(topic::prefix));
  }
  fdds::Topic& topic = core_->acquire_topic(topic_name_, std::move(type));
  writer_ = core_->publisher().create_datawriter(&topic, profile.writer);
  if (writer_ == nullptr) {
    core_->release_topic(topic_name_);
    throw DdsError("could not create writer on " + topic_name_ + " with QoS " + std::string(profile.name));
  }
}

UntypedWriter::~UntypedWriter() {
  if (!wait_for_acknowledgments(close_ack_timeout_)) {
    spdlog::warn("dds: writer on {} closed with unacknowledged samples after {} ms", topic_name_,
                 close_ack_timeout_.count());
  }
  // Fast DDS 2.9 releases a writer's samples one by one while deleting it, and the
  // periodic heartbeat (it keeps firing while any reader has not acknowledged, e.g. a
  // killed process's, matched until its lease ends) then walks the half-released
  // history: it spun for minutes holding the writer's lock (gdb: RTPSGapBuilder::add
  // in add_gaps_for_holes_in_history_ while ~StatefulWriter waited in release_change),
  // so the process never exited. Emptying the history first, under the writer's own
  // lock, leaves the heartbeat nothing to announce (it stops) and deletion nothing to
  // release; what a reader has not acknowledged by now is lost either way.
  std::size_t removed = 0;
  if (writer_->clear_history(&removed) != ReturnCode::RETCODE_OK) {
    spdlog::warn("dds: could not clear the history of the writer on {} before deleting it", topic_name_);
  }
  if (core_->publisher().delete_datawriter(writer_) != ReturnCode::RETCODE_OK) {
    spdlog::warn("dds: could not delete writer on {}", topic_name_);
  }
  core_->release_topic(topic_name_);
}

void UntypedWriter::write(const void* sample) {
  // DataWriter::write takes a non-const pointer but only serialises the sample.
  if (!writer_->write(const_cast<void*>(sample))) {
    throw DdsError("write on " + topic_name_ + " failed (history full of unacknowledged samples for " +
                   std::to_string(qos::kMaxBlockingSeconds) + " s?)");
  }
}

bool UntypedWriter::wait_for_acknowledgments(std::chrono::nanoseconds timeout) {
  // Fast DDS 2.9 reports a timeout here as RETCODE_ERROR, not RETCODE_TIMEOUT.
  return writer_->wait_for_acknowledgments(detail::to_duration(timeout)) == ReturnCode::RETCODE_OK;
}

std::size_t UntypedWriter::matched_count() const {
  fdds::PublicationMatchedStatus status;
  writer_->get_publication_matched_status(status);
  return static_cast<std::size_t>(status.current_count);
}

bool UntypedWriter::wait_for_matched(std::size_t readers, std::chrono::nanoseconds timeout) {
  return detail::wait_for_count(*writer_, fdds::StatusMask::publication_matched(), readers, timeout,
                                [this] { return matched_count(); });
}

}  // namespace covernet::dds
