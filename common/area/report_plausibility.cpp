#include "area/report_plausibility.hpp"

#include <cmath>
#include <utility>

#include "core/step/rejection.hpp"

namespace covernet::core {

ReportPlausibility::ReportPlausibility(std::map<std::string, std::vector<Vec3>> plans, double sensing_time,
                                       double dt, std::string destination)
    : plans_(std::move(plans)), sensing_time_(sensing_time), dt_(dt), destination_(std::move(destination)) {}

std::optional<std::string> ReportPlausibility::check(const Bundle& b, double now) const {
  if (b.observation) return rejection::kWrongKind;  // a rope camera's bundle
  const auto plan = plans_.find(b.id.origin);
  if (plan == plans_.end() || b.destination != destination_) return rejection::kMalformed;
  const std::vector<Vec3>& points = plan->second;
  if (b.id.seq >= points.size()) return rejection::kImplausibleSeq;
  // k+1 hovers of sensing_time at least (flights only add to it); the
  // tolerance absorbs the rounding of summed segment ends.
  const double earliest = static_cast<double>(b.id.seq + 1) * sensing_time_ * (1.0 - 1e-9);
  if (!(now + dt_ >= earliest)) return rejection::kImplausibleSeq;
  const SensingReport& r = b.report;
  if (!(r.position == points[b.id.seq])) return rejection::kOffPlan;
  if (!(r.sensed_at >= earliest && r.sensed_at <= now + dt_ && b.created == r.sensed_at)) {
    return rejection::kOffPlan;
  }
  return std::nullopt;
}

}  // namespace covernet::core
