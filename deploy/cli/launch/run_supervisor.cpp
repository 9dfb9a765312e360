#include "launch/run_supervisor.hpp"

#include <cstdio>
#include <fstream>

#include "core/dtn/store_seal.hpp"

namespace covernet::cli {

RunSupervisor::RunSupervisor(ProcessGroup& children, int restarts, std::chrono::seconds rejoin_timeout,
                             int rejoin_retries, bool tty)
    : children_(children),
      restarts_(restarts),
      restarts_left_(restarts),
      rejoin_timeout_(rejoin_timeout),
      rejoin_retries_left_(rejoin_retries),
      tty_(tty) {}

std::string RunSupervisor::check() {
  if (std::string stop = restart_failed_child(); !stop.empty()) return stop;
  return restart_late_rejoiners();
}

namespace {

// The last error line a child logged ("[error] ..."), or empty.
std::string last_logged_error(const std::string& log_path) {
  std::ifstream in(log_path);
  std::string line;
  std::string last;
  while (std::getline(in, line)) {
    if (const auto at = line.find("[error] "); at != std::string::npos) last = line.substr(at + 8);
  }
  return last;
}

}  // namespace

std::string RunSupervisor::restart_failed_child() {
  const auto failure = children_.first_failure();
  if (!failure) return {};
  // Restarting would only resume from the same loss.
  if (failure->exit_code == core::kExitDamagedStore) {
    damaged_ = DamagedStore{failure->name, last_logged_error(failure->log_path), failure->log_path};
    return failure->name + " found its store damaged and stopped (" +
           (damaged_->what.empty() ? std::string("see its log") : damaged_->what) +
           "); log: " + failure->log_path;
  }
  if (restarts_left_ == 0) return failure->description;
  --restarts_left_;
  std::fprintf(stderr, "%scovernet run: %s; restarting it (%d restart%s left)\n", tty_ ? "\n" : "",
               failure->description.c_str(), restarts_left_, restarts_left_ == 1 ? "" : "s");
  children_.restart(failure->name);
  rejoining_[failure->name] = Clock::now() + rejoin_timeout_;
  return {};
}

// Now and then Fast DDS 2.9 never discovers the participant replacing a
// SIGKILLed one, and the mission would wait for it forever.
std::string RunSupervisor::restart_late_rejoiners() {
  for (auto& [agent, deadline] : rejoining_) {
    if (Clock::now() < deadline) continue;
    if (rejoin_retries_left_ == 0) {
      return agent + " did not rejoin within " + std::to_string(rejoin_timeout_.count()) +
             " s after its restart";
    }
    --rejoin_retries_left_;
    std::fprintf(stderr, "%scovernet run: %s did not rejoin after its restart; starting it again\n",
                 tty_ ? "\n" : "", agent.c_str());
    children_.kill_on_purpose(agent);
    children_.restart(agent);
    deadline = Clock::now() + rejoin_timeout_;
  }
  return {};
}

}  // namespace covernet::cli
