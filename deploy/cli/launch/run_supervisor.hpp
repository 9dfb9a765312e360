#pragma once
// Decides, each time the clock polls while a mission runs, whether it goes on:
// a child that died is started again while --restart allows, and a restarted
// one that does not rejoin in time is started once more, a few times at most.
// A child that found its store damaged is never restarted: it stops the mission.

#include <chrono>
#include <map>
#include <optional>
#include <string>

#include "launch/process_group.hpp"

namespace covernet::cli {

// A hop that exited because its store is not what its seal says (exit 3).
struct DamagedStore {
  std::string hop;
  std::string what;  // the hop's last logged error: which store, what was lost
  std::string log;
};

class RunSupervisor {
 public:
  using Clock = std::chrono::steady_clock;
  // restarts: how many deaths may be repaired in all (--restart N).
  // rejoin_timeout: how long a restarted child may take to announce itself.
  // rejoin_retries: how many times in all one that did not is started again.
  RunSupervisor(ProcessGroup& children, int restarts, std::chrono::seconds rejoin_timeout, int rejoin_retries,
                bool tty);

  // The reason to stop the mission now, or empty.
  std::string check();
  // The agent announced itself to the clock after its restart.
  void rejoined(const std::string& agent) { rejoining_.erase(agent); }
  bool restarted_any() const { return restarts_left_ != restarts_; }
  // The hop whose damaged store stopped the mission, if one did.
  const std::optional<DamagedStore>& damaged_store() const { return damaged_; }

 private:
  std::string restart_failed_child();
  std::string restart_late_rejoiners();

  ProcessGroup& children_;
  const int restarts_;
  int restarts_left_;
  const std::chrono::seconds rejoin_timeout_;
  int rejoin_retries_left_;
  const bool tty_;
  // Processes restarted after a death, until they announce themselves.
  std::map<std::string, Clock::time_point> rejoining_;
  std::optional<DamagedStore> damaged_;
};

}  // namespace covernet::cli
