#include "launch/process_group.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <thread>

#include "launch/child_process.hpp"

namespace covernet::cli {

ProcessGroup::~ProcessGroup() { kill_all(); }

namespace {
std::string_view env_name(std::string_view entry) { return entry.substr(0, entry.find('=')); }
}  // namespace

pid_t ProcessGroup::spawn(const std::vector<std::string>& argv, const std::string& log_path,
                          std::vector<std::string> own_env, std::optional<unsigned> participant_id) {
  // Built before fork: the child may not call setenv (see child_process.hpp).
  if (participant_id) own_env.push_back("COVERNET_PARTICIPANT_ID=" + std::to_string(*participant_id));
  std::vector<std::string> env_text;
  for (char** e = environ; *e != nullptr; ++e) {
    const bool overridden = std::any_of(own_env.begin(), own_env.end(),
                                        [&](const std::string& o) { return env_name(o) == env_name(*e); });
    if (!overridden) env_text.emplace_back(*e);
  }
  env_text.insert(env_text.end(), own_env.begin(), own_env.end());
  std::vector<char*> env;
  for (std::string& e : env_text) env.push_back(e.data());
  env.push_back(nullptr);
  const int log = open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) throw std::runtime_error("cannot open log " + log_path + ": " + std::strerror(errno));
  // Its own process group: a Ctrl-C at the terminal reaches the launcher,
  // which then stops the children in order instead of all dying at once.
  const pid_t pid =
      start_child(argv, ChildSetup{.output_fd = log, .own_process_group = true, .envp = env.data()});
  if (pid < 0) {
    const int error = errno;
    close(log);
    throw std::runtime_error("fork failed for " + argv[0] + ": " + std::strerror(error));
  }
  close(log);
  return pid;
}

void ProcessGroup::start(const std::string& name, const std::vector<std::string>& argv,
                         const std::string& log_path, const std::vector<std::string>& env) {
  if (argv.empty() || access(argv[0].c_str(), X_OK) != 0) {
    throw std::runtime_error("cannot start " + name + ": " + (argv.empty() ? "" : argv[0]) +
                             " is not an executable (is the build complete?)");
  }
  const pid_t pid = spawn(argv, log_path, env);
  children_.push_back(Child{name, argv, log_path, env, pid, true, 0});
}

void ProcessGroup::restart(const std::string& name) {
  for (Child& c : children_) {
    if (c.name != name || c.running) continue;
    std::optional<unsigned> id;
    if (fresh_ids_ && next_participant_id_ <= last_participant_id_) id = next_participant_id_++;
    c.pid = spawn(c.argv, c.log_path, c.env, id);
    c.running = true;
    c.down_on_purpose = false;
    c.status = 0;
  }
}

void ProcessGroup::fresh_participant_ids_on_restart(unsigned first, unsigned last) {
  fresh_ids_ = true;
  next_participant_id_ = first;
  last_participant_id_ = last;
}

void ProcessGroup::kill_on_purpose(const std::string& name) {
  for (Child& c : children_) {
    if (c.name != name || !c.running) continue;
    kill(c.pid, SIGKILL);
    c.status = wait_for_child(c.pid);
    c.running = false;
    c.down_on_purpose = true;
  }
}

bool ProcessGroup::signal(const std::string& name, int sig) {
  bool sent = false;
  for (Child& c : children_) {
    if (c.name == name && c.running) sent = kill(c.pid, sig) == 0 || sent;
  }
  return sent;
}

void ProcessGroup::reap(bool block) {
  for (Child& c : children_) {
    if (!c.running) continue;
    int status = 0;
    const pid_t r = waitpid(c.pid, &status, block ? 0 : WNOHANG);
    if (r == c.pid) {
      c.running = false;
      c.status = status;
    }
  }
}

std::string ProcessGroup::describe(const Child& c) {
  std::string how;
  if (WIFEXITED(c.status)) {
    how = "exited with code " + std::to_string(WEXITSTATUS(c.status));
  } else if (WIFSIGNALED(c.status)) {
    how = std::string("was killed by signal ") + strsignal(WTERMSIG(c.status));
  } else {
    how = "ended";
  }
  return c.name + " " + how + "; log: " + c.log_path;
}

std::optional<ProcessGroup::Failure> ProcessGroup::first_failure() {
  reap(false);
  for (const Child& c : children_) {
    if (!c.running && !c.down_on_purpose) {
      return Failure{c.name, describe(c), WIFEXITED(c.status) ? WEXITSTATUS(c.status) : -1, c.log_path};
    }
  }
  return std::nullopt;
}

std::vector<std::string> ProcessGroup::finish(std::chrono::milliseconds grace) {
  const auto deadline = std::chrono::steady_clock::now() + grace;
  for (;;) {
    reap(false);
    bool any = false;
    for (const Child& c : children_) any = any || c.running;
    if (!any || std::chrono::steady_clock::now() > deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill_all();
  std::vector<std::string> failed;
  for (const Child& c : children_) {
    if (c.down_on_purpose) continue;
    if (!(WIFEXITED(c.status) && WEXITSTATUS(c.status) == 0)) failed.push_back(describe(c));
  }
  return failed;
}

void ProcessGroup::kill_all() {
  for (Child& c : children_) {
    if (!c.running) continue;
    kill(c.pid, SIGTERM);
    kill(c.pid, SIGCONT);  // a frozen child must run to act on it
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  for (;;) {
    reap(false);
    bool any = false;
    for (const Child& c : children_) any = any || c.running;
    if (!any) return;
    if (std::chrono::steady_clock::now() > deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (Child& c : children_) {
    if (c.running) kill(c.pid, SIGKILL);
  }
  reap(true);
}

}  // namespace covernet::cli
