#include "launch/child_process.hpp"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace covernet::cli {

namespace {

// If the launcher ended before the death signal was armed, the child has
// already been handed to another parent and would never get it: it leaves.
void die_with(pid_t launcher, int death_signal) {
  if (prctl(PR_SET_PDEATHSIG, death_signal) != 0 || getppid() != launcher) _exit(127);
}

// Only async-signal-safe calls from here until exec.
[[noreturn]] void become(char* const* args, const ChildSetup& setup, pid_t launcher) {
  die_with(launcher, setup.death_signal);
  if (setup.stdin_fd >= 0) dup2(setup.stdin_fd, STDIN_FILENO);
  if (setup.output_fd >= 0) {
    dup2(setup.output_fd, STDOUT_FILENO);
    dup2(setup.output_fd, STDERR_FILENO);
  }
  if (setup.own_process_group) setpgid(0, 0);
  if (setup.envp != nullptr) {
    execve(args[0], args, setup.envp);
  } else {
    execv(args[0], args);
  }
  const char* what[] = {"exec ", args[0], " failed\n"};
  for (const char* s : what) {
    if (write(STDERR_FILENO, s, std::strlen(s)) < 0) break;
  }
  _exit(127);
}

}  // namespace

pid_t start_child(const std::vector<std::string>& argv, const ChildSetup& setup) {
  if (argv.empty()) {
    errno = EINVAL;
    return -1;
  }
  // Built before fork: the child may not allocate.
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t launcher = getpid();
  const pid_t pid = fork();
  if (pid == 0) become(args.data(), setup, launcher);
  return pid;
}

int wait_for_child(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return status;
}

int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 128;
}

}  // namespace covernet::cli
