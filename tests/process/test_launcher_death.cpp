// An agent's own death signal (the second line behind the launcher's): armed
// only under `covernet run`, it follows the agent's real parent, also when a
// wrapper that forked stands between the launcher and the agent.
#include "process/launcher_death.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <functional>
#include <stdexcept>
#include <string>

namespace covernet::process {
namespace {

// Runs `body` in a child process (so nothing is armed in the test binary)
// and returns its exit code.
int in_child(const std::function<int()>& body) {
  const pid_t pid = fork();
  if (pid == 0) _exit(body());
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int armed_signal() {
  int sig = -1;
  prctl(PR_GET_PDEATHSIG, &sig);
  return sig;
}

TEST(LauncherDeath, AnAgentNotStartedByCovernetRunArmsNothing) {
  EXPECT_EQ(in_child([] {
              unsetenv(kLauncherPidEnv);
              return die_with_launcher() ? armed_signal() : 100;
            }),
            0);
}

TEST(LauncherDeath, UnderALiveLauncherTheAgentArmsSigkill) {
  EXPECT_EQ(in_child([] {
              setenv(kLauncherPidEnv, std::to_string(getppid()).c_str(), 1);
              return die_with_launcher() ? armed_signal() : 100;
            }),
            SIGKILL);
}

TEST(LauncherDeath, ALauncherAlreadyGoneMeansExitNow) {
  const pid_t gone = fork();
  if (gone == 0) _exit(0);
  waitpid(gone, nullptr, 0);
  EXPECT_EQ(in_child([gone] {
              setenv(kLauncherPidEnv, std::to_string(gone).c_str(), 1);
              return die_with_launcher() ? 1 : 0;
            }),
            0);
}

TEST(LauncherDeath, APidThatIsNotOneIsBadInput) {
  for (const char* bad : {"abc", "12x", "-5", "1", "99999999999"}) {
    EXPECT_EQ(in_child([bad] {
                setenv(kLauncherPidEnv, bad, 1);
                try {
                  die_with_launcher();
                } catch (const std::invalid_argument& e) {
                  return std::string(e.what()).find(kLauncherPidEnv) != std::string::npos ? 0 : 2;
                }
                return 1;
              }),
              0)
        << bad;
  }
}

// The helper (subreaper, standing for the launcher) starts a wrapper that
// forks the agent and then ends; the agent, whose parent is the wrapper,
// must die with it by its own signal.
int agent_fate_behind_forking_wrapper() {
  prctl(PR_SET_CHILD_SUBREAPER, 1);
  setenv(kLauncherPidEnv, std::to_string(getpid()).c_str(), 1);
  int ready[2];
  int agent_pid[2];
  if (pipe(ready) != 0 || pipe(agent_pid) != 0) return 255;
  const pid_t wrapper = fork();
  if (wrapper == 0) {
    const pid_t agent = fork();
    if (agent == 0) {
      if (!die_with_launcher()) _exit(3);
      if (write(ready[1], "r", 1) != 1) _exit(4);
      pause();
      _exit(5);
    }
    char c = 0;
    if (write(agent_pid[1], &agent, sizeof agent) != sizeof agent || read(ready[0], &c, 1) != 1) _exit(255);
    _exit(0);
  }
  pid_t agent = -1;
  if (read(agent_pid[0], &agent, sizeof agent) != sizeof agent) return 254;
  waitpid(wrapper, nullptr, 0);
  for (int i = 0; i < 1000; ++i) {
    int status = 0;
    if (waitpid(agent, &status, WNOHANG) == agent) return WIFSIGNALED(status) ? WTERMSIG(status) : 200;
    usleep(10'000);
  }
  kill(agent, SIGKILL);
  waitpid(agent, nullptr, 0);
  return 0;  // still running 10 s after its parent ended
}

TEST(LauncherDeath, AnAgentBehindAWrapperThatForkedDiesWithTheWrapper) {
  EXPECT_EQ(in_child(agent_fate_behind_forking_wrapper), SIGKILL);
}

}  // namespace
}  // namespace covernet::process
