#pragma once
// Collects one step's outgoing envelopes and numbers them per sender, which
// gives receivers their deterministic processing order. One step sends at
// most kMaxEnvelopesPerStep (below what a DDS writer keeps); the rest waits,
// in order, for the next steps, the same in `covernet sim` and over DDS.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "core/step/messages.hpp"

namespace covernet::core {

inline constexpr std::size_t kMaxEnvelopesPerStep = 4096;

class Outbox {
 public:
  explicit Outbox(std::string self, std::size_t per_step = kMaxEnvelopesPerStep)
      : self_(std::move(self)), per_step_(per_step) {}

  void send(const std::string& to, double t, Payload payload) {
    envelopes_.push_back(Envelope{self_, to, next_seq_++, t, std::move(payload)});
  }
  // This step's envelopes: the oldest waiting first, at most per_step.
  std::vector<Envelope> take() {
    const std::size_t n = std::min(per_step_, envelopes_.size());
    std::vector<Envelope> out(std::make_move_iterator(envelopes_.begin()),
                              std::make_move_iterator(envelopes_.begin() + static_cast<std::ptrdiff_t>(n)));
    envelopes_.erase(envelopes_.begin(), envelopes_.begin() + static_cast<std::ptrdiff_t>(n));
    return out;
  }
  // Envelopes carried over to the next step (the agent must run then).
  std::size_t waiting() const { return envelopes_.size(); }
  const std::string& self() const { return self_; }

 private:
  std::string self_;
  std::size_t per_step_;
  std::uint64_t next_seq_ = 0;
  std::deque<Envelope> envelopes_;
};

}  // namespace covernet::core
