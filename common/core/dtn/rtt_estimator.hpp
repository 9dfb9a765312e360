#pragma once
// A link's smoothed round-trip time and its variation, estimated from samples
// as TCP's retransmission timer does (RFC 6298: SRTT, RTTVAR, RTO = SRTT +
// max(G, K x RTTVAR)), here in steps of the mission clock.

#include <cstdint>

namespace covernet::core {

class RttEstimator {
 public:
  // initial_timeout_steps: the timeout before the first sample (RFC 6298's
  // initial RTO, in steps); granularity_steps: G, the clock's tick.
  explicit RttEstimator(double initial_timeout_steps, double granularity_steps = 1.0);

  // A round trip of `steps` measured on a bundle sent once (Karn's rule: a
  // retransmitted bundle's ack could answer either transmission).
  void sample(double steps);

  bool measured() const { return samples_ > 0; }
  std::uint64_t samples() const { return samples_; }
  double smoothed() const { return srtt_; }
  double variation() const { return rttvar_; }
  // The retransmission timeout in whole steps, never below `floor_steps`.
  std::uint64_t timeout_steps(std::uint64_t floor_steps) const;

  // Restores a saved estimate (a restarted hop goes on where it stopped).
  void restore(double smoothed, double variation, std::uint64_t samples);

  static constexpr double kAlpha = 1.0 / 8.0;  // RFC 6298's gain of SRTT
  static constexpr double kBeta = 1.0 / 4.0;   // and of RTTVAR
  static constexpr double kK = 4.0;

 private:
  double initial_;
  double granularity_;
  double srtt_ = 0.0;
  double rttvar_ = 0.0;
  std::uint64_t samples_ = 0;
};

}  // namespace covernet::core
