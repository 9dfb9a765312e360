#include "core/dtn/rtt_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace covernet::core {

RttEstimator::RttEstimator(double initial_timeout_steps, double granularity_steps)
    : initial_(initial_timeout_steps), granularity_(granularity_steps) {
  if (!(initial_timeout_steps > 0.0) || !(granularity_steps > 0.0)) {
    throw std::invalid_argument("RttEstimator: the initial timeout and the granularity must be positive");
  }
}

void RttEstimator::sample(double steps) {
  if (!(steps >= 0.0)) throw std::invalid_argument("RttEstimator: a round trip cannot be negative");
  if (samples_ == 0) {
    srtt_ = steps;
    rttvar_ = steps / 2.0;
  } else {
    rttvar_ = (1.0 - kBeta) * rttvar_ + kBeta * std::abs(srtt_ - steps);
    srtt_ = (1.0 - kAlpha) * srtt_ + kAlpha * steps;
  }
  ++samples_;
}

std::uint64_t RttEstimator::timeout_steps(std::uint64_t floor_steps) const {
  const double rto = measured() ? srtt_ + std::max(granularity_, kK * rttvar_) : initial_;
  // A round trip measured in whole steps: a timer of 2.1 steps fires at 3.
  const auto whole = static_cast<std::uint64_t>(std::ceil(rto - 1e-9));
  return std::max(floor_steps, whole);
}

void RttEstimator::restore(double smoothed, double variation, std::uint64_t samples) {
  srtt_ = smoothed;
  rttvar_ = variation;
  samples_ = samples;
}

}  // namespace covernet::core
