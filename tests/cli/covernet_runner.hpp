#pragma once
// Runs the real `covernet` binary for the front-door tests and captures its
// stdout, stderr and exit code.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>

#include <gtest/gtest.h>

namespace covernet::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Removes a scratch folder once all tests of the binary have run.
class ScratchCleanup : public ::testing::Environment {
 public:
  explicit ScratchCleanup(std::filesystem::path dir) : dir_(std::move(dir)) {}
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }

 private:
  std::filesystem::path dir_;
};

// A scratch folder for one test binary run, named after `tag` and the pid.
inline std::filesystem::path scratch_dir(const std::string& tag) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("covernet-" + tag + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string quoted(const std::string& s) { return "'" + s + "'"; }

// `<binary> <args>`; stderr goes through a file in `scratch`.
inline CommandResult run_program(const std::string& binary, const std::string& args,
                                 const std::filesystem::path& scratch) {
  const auto err_file = scratch / "stderr.txt";
  const std::string command = quoted(binary) + " " + args + " 2>" + quoted(err_file.string()) + " </dev/null";
  CommandResult run;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) run.out.append(buffer, n);
  const int status = ::pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_file);
  std::ostringstream text;
  text << err.rdbuf();
  run.err = text.str();
  return run;
}

#ifdef COVERNET_BIN
// `covernet <args>`.
inline CommandResult run_covernet(const std::string& args, const std::filesystem::path& scratch) {
  return run_program(COVERNET_BIN, args, scratch);
}
#endif

}  // namespace covernet::testing
