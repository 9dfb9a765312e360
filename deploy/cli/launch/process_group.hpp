#pragma once
// The launcher's children: starts each agent process with its output going to
// its own log file, notices the first one that dies unexpectedly, and stops
// them all (SIGTERM, then SIGKILL) however the launcher ends.

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace covernet::cli {

class ProcessGroup {
 public:
  ProcessGroup() = default;
  ~ProcessGroup();  // stops whatever is still running
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  // Starts `argv[0]` with stdout and stderr appended to `log_path` and the
  // launcher's environment plus `env` ("NAME=value", also on every restart:
  // a child's own clock key). Throws std::runtime_error if the program does
  // not exist or fork fails.
  void start(const std::string& name, const std::vector<std::string>& argv, const std::string& log_path,
             const std::vector<std::string>& env = {});

  struct Failure {
    std::string name;
    std::string description;  // "name exited with code N; log: PATH"
    int exit_code = -1;       // -1 if it did not exit (killed by a signal)
    std::string log_path;
  };
  // The first child that ended before finish() was called, or nullopt while all run.
  std::optional<Failure> first_failure();
  // Starts an ended child again with the same command line and log.
  void restart(const std::string& name);
  // From now on a restarted child gets $COVERNET_PARTICIPANT_ID = the next
  // unused id of [first, last] (then Fast DDS's own choice again). With
  // shared memory, a restart that takes its killed predecessor's id reopens
  // that one's port segment, while peers keep writing to the old one: Fast
  // DDS 2.9 then never delivers to the new process.
  void fresh_participant_ids_on_restart(unsigned first, unsigned last);
  // Fault injection: SIGKILLs a running child and reaps it; until restart()
  // it counts as down on purpose, not as a failure.
  void kill_on_purpose(const std::string& name);
  // Sends `signal` (SIGSTOP, SIGCONT) to a running child; false if none runs.
  bool signal(const std::string& name, int signal);
  // Waits up to `grace` for every child to exit on its own, then kills the
  // rest. Returns the names of children that ended with a non-zero status.
  std::vector<std::string> finish(std::chrono::milliseconds grace);
  // Kills every child now.
  void kill_all();
  std::size_t size() const { return children_.size(); }

 private:
  struct Child {
    std::string name;
    std::vector<std::string> argv;
    std::string log_path;
    std::vector<std::string> env;
    pid_t pid = -1;
    bool running = true;
    bool down_on_purpose = false;
    int status = 0;
  };
  void reap(bool block);
  // participant_id: the child's $COVERNET_PARTICIPANT_ID, if any.
  static pid_t spawn(const std::vector<std::string>& argv, const std::string& log_path,
                     std::vector<std::string> env, std::optional<unsigned> participant_id = std::nullopt);
  static std::string describe(const Child& c);

  std::vector<Child> children_;
  unsigned next_participant_id_ = 0;
  unsigned last_participant_id_ = 0;
  bool fresh_ids_ = false;
};

}  // namespace covernet::cli
