#include "process/launcher_death.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace covernet::process {

namespace {

pid_t launcher_pid(const char* text) {
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || value <= 1 || value > 4194304) {
    throw std::invalid_argument(std::string("$") + kLauncherPidEnv + "='" + text + "' is not a process id");
  }
  return static_cast<pid_t>(value);
}

bool alive(pid_t pid) { return kill(pid, 0) == 0 || errno != ESRCH; }

}  // namespace

bool die_with_launcher() {
  const char* env = std::getenv(kLauncherPidEnv);
  if (env == nullptr || *env == '\0') return true;
  const pid_t launcher = launcher_pid(env);
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  // Checked after arming: a launcher that ends from now on sends the signal.
  return alive(launcher);
}

}  // namespace covernet::process
