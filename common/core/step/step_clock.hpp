#pragma once
// Sim time on the step grid t_k = k * dt (docs/model.md#time). Every conversion between
// steps and seconds goes through here so that all agents round alike.

#include <cmath>
#include <cstdint>
#include <limits>

#include "core/step/agent.hpp"

namespace covernet::core {

class StepClock {
 public:
  explicit StepClock(double dt) : dt_(dt) {}
  double dt() const { return dt_; }
  double time(std::uint64_t step) const { return static_cast<double>(step) * dt_; }
  // The last step whose look-ahead (t_k, t_k+1] still reaches instant t:
  // the step an agent must run at to act on something happening at t.
  std::uint64_t step_reaching(double t) const {
    if (!std::isfinite(t)) return kNoEvent;
    const double k = std::ceil(t / dt_) - 1.0;
    return k <= 0.0 ? 0 : static_cast<std::uint64_t>(k);
  }

 private:
  double dt_;
};

}  // namespace covernet::core
