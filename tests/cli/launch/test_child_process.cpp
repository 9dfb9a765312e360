// start_child's death signal: a child outlives neither a launcher that exits
// nor one killed with SIGKILL, also through programs that exec (env, sh).
#include "launch/child_process.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

namespace covernet::cli {
namespace {

// How the orphan ended, as the stand-in reports it: the signal, 200 + an
// exit code, or 0 if it still ran after 10 s.
int how_it_ended(pid_t child) {
  for (int i = 0; i < 1000; ++i) {
    int status = 0;
    if (waitpid(child, &status, WNOHANG) == child) {
      return WIFSIGNALED(status) ? WTERMSIG(status) : 200 + WEXITSTATUS(status);
    }
    usleep(10'000);
  }
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  return 0;
}

// A stand-in launcher starts `argv` (which prints "ready" once it runs), waits
// for that line, then ends by `launcher_end`. Everything runs under a helper
// process that is the subreaper of both, so the orphan comes back to it.
int orphan_fate(const std::vector<std::string>& argv, int death_signal, int launcher_end) {
  const pid_t helper = fork();
  if (helper == 0) {
    prctl(PR_SET_CHILD_SUBREAPER, 1);
    int out[2];
    if (pipe2(out, O_CLOEXEC) != 0) _exit(255);
    int pid_pipe[2];
    if (pipe(pid_pipe) != 0) _exit(255);
    const pid_t launcher = fork();
    if (launcher == 0) {
      const pid_t child = start_child(argv, ChildSetup{.output_fd = out[1], .death_signal = death_signal});
      if (write(pid_pipe[1], &child, sizeof child) != sizeof child) _exit(255);
      char c = 0;
      if (read(out[0], &c, 1) != 1) _exit(255);  // the child runs its program
      if (launcher_end != 0) raise(launcher_end);
      _exit(0);
    }
    close(out[1]);
    pid_t child = -1;
    if (read(pid_pipe[0], &child, sizeof child) != sizeof child) _exit(254);
    waitpid(launcher, nullptr, 0);
    _exit(how_it_ended(child));
  }
  int status = 0;
  waitpid(helper, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const std::vector<std::string> kReadyThenSleep{"/bin/sh", "-c", "echo ready; exec sleep 30"};

TEST(ChildProcess, AChildIsKilledWhenItsLauncherIsKilled) {
  EXPECT_EQ(orphan_fate(kReadyThenSleep, SIGKILL, SIGKILL), SIGKILL);
}

TEST(ChildProcess, AChildIsKilledWhenItsLauncherExits) {
  EXPECT_EQ(orphan_fate(kReadyThenSleep, SIGKILL, 0), SIGKILL);
}

TEST(ChildProcess, TheDeathSignalCanBeOneTheChildHandles) {
  EXPECT_EQ(orphan_fate(kReadyThenSleep, SIGTERM, SIGKILL), SIGTERM);
}

TEST(ChildProcess, TheSignalReachesTheProgramAWrapperExecs) {
  // As `ip netns exec NS env VAR=... AGENT` does: each program execs the next.
  std::vector<std::string> argv{"/usr/bin/env", "COVERNET_X=1"};
  argv.insert(argv.end(), kReadyThenSleep.begin(), kReadyThenSleep.end());
  EXPECT_EQ(orphan_fate(argv, SIGKILL, SIGKILL), SIGKILL);
}

}  // namespace
}  // namespace covernet::cli
