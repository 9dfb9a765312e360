#pragma once
// Writer<T>: publishes generated IDL type T on one covernet topic with one of our QoS
// profiles. Not copyable (it owns a DDS entity); movable.

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>

#include "dds/qos.hpp"
#include "dds/type_support.hpp"
#include "dds/untyped_writer.hpp"

namespace covernet::dds {

template <class T, class PubSubT = pubsub_type_t<T>>
class Writer {
  static_assert(std::is_same_v<typename PubSubT::type, T>, "PubSubT does not serialise T");

 public:
  /// Default close timeout: how long the destructor waits for acknowledgements.
  static constexpr std::chrono::milliseconds kDefaultCloseAckTimeout{5000};

  Writer(const Participant& participant, std::string_view topic_name, const QosProfile& profile,
         std::chrono::milliseconds close_ack_timeout = kDefaultCloseAckTimeout)
      : impl_(std::make_unique<UntypedWriter>(participant, std::string(topic_name),
                                              std::make_unique<PubSubT>(), profile, close_ack_timeout)) {}

  /// Throws DdsError if the sample could not be queued (see UntypedWriter::write).
  void write(const T& sample) { impl_->write(&sample); }

  /// True once all matched readers acknowledged everything written so far.
  bool wait_for_acknowledgments(std::chrono::nanoseconds timeout) {
    return impl_->wait_for_acknowledgments(timeout);
  }

  std::size_t matched_count() const { return impl_->matched_count(); }
  bool wait_for_matched(std::size_t readers, std::chrono::nanoseconds timeout) {
    return impl_->wait_for_matched(readers, timeout);
  }
  const std::string& topic_name() const { return impl_->topic_name(); }

 private:
  std::unique_ptr<UntypedWriter> impl_;
};

}  // namespace covernet::dds
