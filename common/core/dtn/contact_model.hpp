#pragma once
// Whether a link may carry a transmission at a step boundary (range and outage
// windows), and whether a given transmission is lost. Loss is drawn from a
// counter-based hash of (seed, link, message, step), not from a stream, so the
// verdict does not depend on the order in which agents ask: `sim` and `run`
// draw the same losses.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/geometry/vec3.hpp"

namespace covernet::core {

// [start, end) in sim seconds during which the link is down.
struct Outage {
  double start = 0.0;
  double end = 0.0;
};

struct LinkSpec {
  double range = std::numeric_limits<double>::infinity();  // up iff distance <= range
  double loss = 0.0;                                       // P(transmission lost)
  std::vector<Outage> outages;
  // Transport-level impairments: applied to real packets by `covernet run`
  // (DDS retransmits underneath), never by this model.
  double packet_loss = 0.0;  // fraction of UDP packets dropped, each direction
  double bandwidth = 0.0;    // bytes/s cap on the real link, 0 = none (--netns only)
};

class ContactModel {
 public:
  explicit ContactModel(std::uint64_t seed) : seed_(seed) {}

  static bool in_outage(const LinkSpec& link, double t);
  static bool up(const LinkSpec& link, double t, Vec3 a, Vec3 b);
  // First step in [from, limit] whose boundary k * dt lies outside every
  // outage (limit if none does): when a range-less link next comes up.
  static std::uint64_t first_step_up(const LinkSpec& link, double dt, std::uint64_t from,
                                     std::uint64_t limit);

  // `message_key` identifies what is sent (e.g. a bundle id hash); `step`
  // separates retransmissions of the same message.
  bool lost(const LinkSpec& link, const std::string& from, const std::string& to, std::uint64_t message_key,
            std::uint64_t step) const;

  std::uint64_t seed() const { return seed_; }

 private:
  std::uint64_t seed_;
};

// Stable 64-bit hash of a string (FNV-1a), the same on every platform and run.
std::uint64_t stable_hash(const std::string& s);
// SplitMix64 finaliser: a well-mixed 64-bit value from any 64-bit input.
std::uint64_t mix64(std::uint64_t x);

}  // namespace covernet::core
