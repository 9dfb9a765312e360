#pragma once
// Internal: samples whose claimed sender cannot be checked yet, held instead
// of dropped. In plain mode Fast DDS can deliver a participant's first samples
// before its discovery reports the participant (on a short mission, all of
// them); they wait until the participant is reported, a time limit passes or
// too many wait, and are then decided with the waiting check.

#include <chrono>
#include <cstddef>
#include <deque>
#include <optional>
#include <utility>
#include <vector>

#include "dds/participant_key.hpp"

namespace covernet::dds::detail {

template <class T>
class UndecidedSamples {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::seconds kHoldFor{10};
  static constexpr std::size_t kMaxHeld = 100'000;

  /// Adds `fresh` (written by `writers`, index for index) to what is held and
  /// returns, in arrival order, what `check` now says its claimed sender wrote.
  /// Check: genuine_now(claimed, writer) -> optional<bool>, genuine(...) -> bool
  /// (which may wait). `final`: decide every sample now.
  template <class Check, class ClaimedSender>
  std::vector<T> sort_out(std::vector<T>& fresh, const std::vector<ParticipantKey>& writers,
                          const Check& check, ClaimedSender claimed, bool final,
                          Clock::time_point now = Clock::now()) {
    for (std::size_t i = 0; i < fresh.size(); ++i) held_.push_back({std::move(fresh[i]), writers[i], now});
    const bool too_many = held_.size() > kMaxHeld;
    std::vector<T> kept;
    std::deque<Held> still_held;
    for (Held& h : held_) {
      std::optional<bool> verdict = check.genuine_now(claimed(h.value), h.writer);
      if (!verdict && (final || too_many || now - h.since >= kHoldFor)) {
        verdict = check.genuine(claimed(h.value), h.writer);
      }
      if (!verdict) {
        still_held.push_back(std::move(h));
      } else if (*verdict) {
        kept.push_back(std::move(h.value));
      }
    }
    held_ = std::move(still_held);
    return kept;
  }

  std::size_t held() const { return held_.size(); }

 private:
  struct Held {
    T value;
    ParticipantKey writer;
    Clock::time_point since;
  };
  std::deque<Held> held_;
};

}  // namespace covernet::dds::detail
