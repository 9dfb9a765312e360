#include "launch/progress_line.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace covernet::cli {

ProgressLine::ProgressLine(const LaunchPlan& mission, std::chrono::steady_clock::time_point wall_start)
    : mission_(mission),
      wall_start_(wall_start),
      tty_(isatty(STDERR_FILENO) != 0),
      interval_(tty_ ? 250 : 3000),
      last_print_(std::chrono::steady_clock::now() - interval_) {}

void ProgressLine::print(double time, double mscr, std::uint64_t delivered, std::uint64_t generated,
                         std::uint64_t steps_executed, const std::string& note) {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_print_ < interval_) return;
  last_print_ = now;
  printed_ = true;
  const double wall = std::chrono::duration<double>(now - wall_start_).count();
  const double rate = static_cast<double>(steps_executed) / std::max(wall, 1e-9);
  std::fprintf(stderr, "%s  t = %8.1f s   %s   %6.0f steps/s%s %s", tty_ ? "\r" : "", time,
               mission_.progress_figures(mscr, delivered, generated).c_str(), rate, note.c_str(),
               tty_ ? "" : "\n");
}

void ProgressLine::finish() {
  if (tty_ && printed_) std::fprintf(stderr, "\n");
  printed_ = false;
}

}  // namespace covernet::cli
