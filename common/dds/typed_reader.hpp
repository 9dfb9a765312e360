#pragma once
// Reader<T>: takes generated IDL type T from one covernet topic with one of our QoS
// profiles. Polling (take) plus an optional blocking wait; no listener callbacks, so
// no DDS thread ever runs our code. Not copyable (it owns a DDS entity); movable.

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "dds/qos.hpp"
#include "dds/type_support.hpp"
#include "dds/untyped_reader.hpp"

namespace covernet::dds {

template <class T, class PubSubT = pubsub_type_t<T>>
class Reader {
  static_assert(std::is_same_v<typename PubSubT::type, T>, "PubSubT does not serialise T");

 public:
  Reader(const Participant& participant, std::string_view topic_name, const QosProfile& profile)
      : impl_(std::make_unique<UntypedReader>(participant, std::string(topic_name),
                                              std::make_unique<PubSubT>(), profile)) {}

  /// Appends every available sample to `out` in arrival order; returns how many.
  std::size_t take(std::vector<T>& out) {
    std::size_t n = 0;
    for (;;) {
      T sample{};
      if (!impl_->take_next(&sample)) return n;
      out.push_back(std::move(sample));
      ++n;
    }
  }

  /// As take(out), and the participant that wrote each sample into `writers`.
  std::size_t take(std::vector<T>& out, std::vector<ParticipantKey>& writers) {
    std::size_t n = 0;
    for (;;) {
      T sample{};
      ParticipantKey writer{};
      if (!impl_->take_next(&sample, &writer)) return n;
      out.push_back(std::move(sample));
      writers.push_back(writer);
      ++n;
    }
  }

  /// Every available sample, in arrival order (empty if none).
  std::vector<T> take() {
    std::vector<T> out;
    take(out);
    return out;
  }

  /// Blocks until a sample is available or `timeout` passes; true if one is.
  bool wait(std::chrono::nanoseconds timeout) { return impl_->wait_for_data(timeout); }

  std::size_t matched_count() const { return impl_->matched_count(); }
  bool wait_for_matched(std::size_t writers, std::chrono::nanoseconds timeout) {
    return impl_->wait_for_matched(writers, timeout);
  }
  /// Samples the middleware reported lost (should stay 0 on reliable_stream).
  std::size_t lost_count() const { return impl_->lost_count(); }
  const std::string& topic_name() const { return impl_->topic_name(); }

 private:
  std::unique_ptr<UntypedReader> impl_;
};

}  // namespace covernet::dds
