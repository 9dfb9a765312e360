#pragma once
// The one progress line of `covernet run` and `covernet sim`: sim time, the
// mission kind's figures (launch_plan.hpp) and the step rate. On a terminal it
// updates in place; in a log, a line every few seconds. The first line comes
// at once, so that a long run is visibly alive from its start.

#include <chrono>
#include <cstdint>
#include <string>

#include "launch/launch_plan.hpp"

namespace covernet::cli {

class ProgressLine {
 public:
  ProgressLine(const LaunchPlan& mission, std::chrono::steady_clock::time_point wall_start);
  // Whether print() would print now (callers can skip summing their figures).
  bool due() const { return std::chrono::steady_clock::now() - last_print_ >= interval_; }
  // `note` ends the line (e.g. real time's lag); mscr is the area's, 0 elsewhere.
  void print(double time, double mscr, std::uint64_t delivered, std::uint64_t generated,
             std::uint64_t steps_executed, const std::string& note = "");
  // Ends an in-place line, if one was printed.
  void finish();

 private:
  const LaunchPlan& mission_;
  const std::chrono::steady_clock::time_point wall_start_;
  const bool tty_;
  const std::chrono::milliseconds interval_;
  std::chrono::steady_clock::time_point last_print_;
  bool printed_ = false;
};

}  // namespace covernet::cli
