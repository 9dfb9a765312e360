#include "core/coverage/camera_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace covernet::core {

std::string_view to_string(RepeatMode mode) {
  switch (mode) {
    case RepeatMode::none:
      return "none";
    case RepeatMode::loop:
      return "loop";
    case RepeatMode::back_and_forth:
      return "back_and_forth";
  }
  return "none";
}

std::optional<RepeatMode> parse_repeat_mode(std::string_view text) {
  for (RepeatMode mode : {RepeatMode::none, RepeatMode::loop, RepeatMode::back_and_forth}) {
    if (text == to_string(mode)) return mode;
  }
  return std::nullopt;
}

namespace {
bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("camera trajectory: " + what);
}
}  // namespace

CameraTrajectory::CameraTrajectory(std::vector<Waypoint> waypoints, double speed, RepeatMode repeat,
                                   double start_time)
    : waypoints_(std::move(waypoints)), speed_(speed), repeat_(repeat), start_time_(start_time) {
  require(!waypoints_.empty(), "needs at least one waypoint");
  require(speed_ > 0.0 && std::isfinite(speed_), "speed must be positive and finite");
  require(start_time_ >= 0.0 && std::isfinite(start_time_), "start time must be >= 0 and finite");
  for (const Waypoint& w : waypoints_) {
    require(finite(w.position), "waypoint positions must be finite");
    require(w.dwell >= 0.0 && std::isfinite(w.dwell), "dwell must be >= 0 and finite");
    require(!w.leg_speed || (*w.leg_speed > 0.0 && std::isfinite(*w.leg_speed)),
            "leg speed must be positive and finite");
  }

  // The order in which one repetition visits the waypoints. For loop and
  // back_and_forth it ends on arriving back at the first waypoint, whose
  // dwell then opens the next repetition.
  const std::size_t n = waypoints_.size();
  std::vector<std::size_t> visits;
  for (std::size_t i = 0; i < n; ++i) visits.push_back(i);
  if (repeat_ == RepeatMode::loop && n > 1) visits.push_back(0);
  if (repeat_ == RepeatMode::back_and_forth && n > 1) {
    for (std::size_t i = n - 1; i-- > 0;) visits.push_back(i);
  }
  if (repeat_ != RepeatMode::none && n == 1) visits.push_back(0);

  double t = 0.0;
  for (std::size_t k = 0; k + 1 < visits.size(); ++k) {
    const Waypoint& here = waypoints_[visits[k]];
    const Waypoint& next = waypoints_[visits[k + 1]];
    if (here.dwell > 0.0) {
      cycle_.push_back({t, t + here.dwell, here.position, here.position});
      t += here.dwell;
    }
    // back_and_forth walks each leg back too; it keeps the speed of the leg's
    // lower-index end. A loop's closing leg belongs to the last waypoint.
    const bool backwards = repeat_ == RepeatMode::back_and_forth && visits[k + 1] + 1 == visits[k];
    const Waypoint& leg_owner = backwards ? next : here;
    const double v = leg_owner.leg_speed.value_or(speed_);
    const double length = distance(here.position, next.position);
    if (length > 0.0) {
      cycle_.push_back({t, t + length / v, here.position, next.position});
      t += length / v;
    }
  }
  cycle_duration_ = t;
}

std::vector<MotionSegment> CameraTrajectory::segments(double horizon) const {
  if (!std::isfinite(horizon) || horizon < 0.0) {
    throw std::invalid_argument("camera trajectory: horizon must be finite and >= 0");
  }
  std::vector<MotionSegment> out;
  if (horizon == 0.0) return out;

  if (repeat_ != RepeatMode::none && cycle_duration_ > 0.0) {
    const double repetitions = std::ceil(std::max(0.0, horizon - start_time_) / cycle_duration_);
    if (repetitions * static_cast<double>(cycle_.size()) > static_cast<double>(kMaxSegments)) {
      throw std::length_error("camera trajectory: more than " + std::to_string(kMaxSegments) +
                              " segments within the horizon");
    }
  }

  // Each segment starts where the previous one ended, so the list is exactly
  // contiguous despite rounding in the repetition offsets.
  double last_end = 0.0;
  const auto emit = [&](double t_end, Vec3 from, Vec3 to) {
    if (t_end <= last_end) return true;
    MotionSegment s{last_end, t_end, from, to};
    if (t_end >= horizon) {
      s.to = s.position_at(horizon);
      s.t_end = horizon;
      out.push_back(s);
      last_end = horizon;
      return false;
    }
    out.push_back(s);
    last_end = t_end;
    return true;
  };

  const Vec3 first = waypoints_.front().position;
  if (start_time_ > 0.0 && !emit(start_time_, first, first)) return out;

  if (repeat_ == RepeatMode::none || cycle_duration_ == 0.0) {
    for (const MotionSegment& s : cycle_) {
      if (!emit(start_time_ + s.t_end, s.from, s.to)) return out;
    }
    const Vec3 rest = repeat_ == RepeatMode::none ? waypoints_.back().position : first;
    emit(horizon, rest, rest);
    return out;
  }

  for (double k = 0.0;; k += 1.0) {
    const double offset = start_time_ + k * cycle_duration_;
    for (const MotionSegment& s : cycle_) {
      if (!emit(offset + s.t_end, s.from, s.to)) return out;
    }
  }
}

Vec3 CameraTrajectory::position_at(double t) const {
  const Vec3 first = waypoints_.front().position;
  if (!(t > start_time_)) return first;
  double rel = t - start_time_;
  if (repeat_ == RepeatMode::none) {
    if (rel >= cycle_duration_) return waypoints_.back().position;
  } else {
    if (cycle_duration_ == 0.0) return first;
    rel = std::fmod(rel, cycle_duration_);
  }
  const auto it = std::upper_bound(cycle_.begin(), cycle_.end(), rel,
                                   [](double x, const MotionSegment& s) { return x < s.t_end; });
  if (it == cycle_.end()) return repeat_ == RepeatMode::none ? waypoints_.back().position : first;
  return it->position_at(rel);
}

}  // namespace covernet::core
