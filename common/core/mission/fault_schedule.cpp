#include "core/mission/fault_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace covernet::core {

const char* to_string(FaultEvent event) {
  switch (event) {
    case FaultEvent::kill:
      return "kill";
    case FaultEvent::restart:
      return "restart";
    case FaultEvent::freeze:
      return "freeze";
    case FaultEvent::thaw:
      return "thaw";
  }
  return "?";
}

namespace {
// The first step whose boundary k * dt is at or after t.
std::uint64_t step_at_or_after(double t, double dt) {
  return static_cast<std::uint64_t>(std::max(0.0, std::ceil(t / dt - 1e-9)));
}
}  // namespace

FaultSchedule::FaultSchedule(std::vector<Fault> faults, double dt)
    : faults_(std::move(faults)), dt_(dt), phase_(faults_.size(), Phase::waiting) {}

FaultEvent FaultSchedule::start_event(const Fault& f) {
  return f.action == FaultAction::kill ? FaultEvent::kill : FaultEvent::freeze;
}
FaultEvent FaultSchedule::end_event(const Fault& f) {
  return f.action == FaultAction::kill ? FaultEvent::restart : FaultEvent::thaw;
}

std::uint64_t FaultSchedule::start_step(std::size_t i) const { return step_at_or_after(faults_[i].at, dt_); }
std::uint64_t FaultSchedule::end_step(std::size_t i) const {
  if (faults_[i].permanent()) return std::numeric_limits<std::uint64_t>::max();
  return std::max(start_step(i), step_at_or_after(faults_[i].end(), dt_));
}

std::vector<FaultStep> FaultSchedule::due(std::uint64_t step, const std::vector<std::string>& needed) {
  std::vector<FaultStep> out;
  auto ends_now = [&](std::size_t i) {
    if (faults_[i].permanent()) return false;  // the mission carries on without it
    const bool is_needed = std::find(needed.begin(), needed.end(), faults_[i].target) != needed.end();
    return step >= end_step(i) || is_needed;
  };
  // Faults in progress end first: a later fault on the same target may start now.
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (phase_[i] == Phase::active && ends_now(i)) {
      out.push_back({end_event(faults_[i]), faults_[i].target, i});
      phase_[i] = Phase::over;
    }
  }
  // faults_ is sorted by start, so two skipped-over faults on one target
  // come out start, end, start, end.
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (phase_[i] != Phase::waiting || start_step(i) > step) continue;
    out.push_back({start_event(faults_[i]), faults_[i].target, i});
    phase_[i] = Phase::active;
    if (ends_now(i)) {
      out.push_back({end_event(faults_[i]), faults_[i].target, i});
      phase_[i] = Phase::over;
    }
  }
  return out;
}

std::vector<FaultStep> FaultSchedule::finish() {
  std::vector<FaultStep> out;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (phase_[i] != Phase::active) continue;
    if (faults_[i].permanent()) {
      phase_[i] = Phase::over;  // it stays dead
      continue;
    }
    out.push_back({end_event(faults_[i]), faults_[i].target, i});
    phase_[i] = Phase::over;
  }
  return out;
}

std::vector<std::size_t> FaultSchedule::never_started() const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (phase_[i] == Phase::waiting) out.push_back(i);
  }
  return out;
}

}  // namespace covernet::core
