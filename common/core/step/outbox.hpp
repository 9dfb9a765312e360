#pragma once
// Collects one step's outgoing envelopes and numbers them per sender, which
// gives receivers their deterministic processing order.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/step/messages.hpp"

namespace covernet::core {

class Outbox {
 public:
  explicit Outbox(std::string self) : self_(std::move(self)) {}

  void send(const std::string& to, double t, Payload payload) {
    envelopes_.push_back(Envelope{self_, to, next_seq_++, t, std::move(payload)});
  }
  std::vector<Envelope> take() { return std::exchange(envelopes_, {}); }
  const std::string& self() const { return self_; }

 private:
  std::string self_;
  std::uint64_t next_seq_ = 0;
  std::vector<Envelope> envelopes_;
};

}  // namespace covernet::core
