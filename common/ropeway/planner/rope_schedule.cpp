#include "ropeway/planner/rope_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace covernet::core {

RopeSchedule::RopeSchedule(std::array<Vec3, 2> ends, double speed, std::array<double, 2> dwell)
    : ends_(ends), speed_(speed), dwell_(dwell) {
  if (!(speed_ > 0.0) || !std::isfinite(speed_))
    throw std::invalid_argument("rope camera speed must be positive");
  for (double d : dwell_) {
    if (!(d >= 0.0) || !std::isfinite(d)) throw std::invalid_argument("rope camera dwell must be >= 0");
  }
  if (!(distance(ends_[0], ends_[1]) > 0.0)) throw std::invalid_argument("rope has zero length");
}

RopeLeg RopeSchedule::hover_at(std::size_t end, double t) const {
  return RopeLeg{MotionSegment{t, t + dwell_[end], ends_[end], ends_[end]}, true, end};
}

RopeLeg RopeSchedule::travel_to(std::size_t end, double t, Vec3 from) const {
  return RopeLeg{MotionSegment{t, t + distance(from, ends_[end]) / speed_, from, ends_[end]}, false, end};
}

RopeLeg RopeSchedule::first() const {
  return dwell_[0] > 0.0 ? hover_at(0, 0.0) : travel_to(1, 0.0, ends_[0]);
}

RopeLeg RopeSchedule::after(const RopeLeg& leg) const {
  const double t = leg.motion.t_end;
  if (leg.hover) return travel_to(1 - leg.end, t, ends_[leg.end]);
  return dwell_[leg.end] > 0.0 ? hover_at(leg.end, t) : travel_to(1 - leg.end, t, ends_[leg.end]);
}

RopeLeg RopeSchedule::continued(const RopeLeg& leg, double t) const {
  if (!leg.hover)
    return RopeLeg{MotionSegment{t, leg.motion.t_end, leg.motion.position_at(t), leg.motion.to}, false,
                   leg.end};
  const double end = std::max(t, leg.motion.t_begin + dwell_[leg.end]);
  return RopeLeg{MotionSegment{t, end, ends_[leg.end], ends_[leg.end]}, true, leg.end};
}

void RopeSchedule::set_dwell(std::size_t end, double seconds) {
  if (!(seconds >= 0.0) || !std::isfinite(seconds))
    throw std::invalid_argument("rope camera dwell must be >= 0");
  dwell_.at(end) = seconds;
}

}  // namespace covernet::core
