#pragma once
// Shared by the bundle store and report log tests: a temporary directory that
// cleans itself up, a child process that dies by SIGKILL, and exact
// (bit-for-bit) comparison of bundles.

#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <system_error>
#include <vector>

#include "core/step/bundle.hpp"

namespace covernet::test {

// A fresh directory under the system temp dir ($TMPDIR or /tmp), removed with
// everything in it on destruction.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "covernet-test-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw std::system_error(errno, std::generic_category(), "mkdtemp " + pattern);
    }
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path file(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// Runs `body` in a forked child that then kills itself with SIGKILL — no
// destructors, no atexit, no flushing: what kill -9 does. Returns once the
// child is dead; fails the test unless it died of that SIGKILL (e.g. body
// threw). The caller must not hold the files the child opens.
inline void run_child_then_sigkill(const std::function<void()>& body) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  ASSERT_NE(pid, -1) << "fork failed";
  if (pid == 0) {
    try {
      body();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "crash child: %s\n", e.what());
      ::_exit(3);
    } catch (...) {
      ::_exit(4);
    }
    ::raise(SIGKILL);
    ::_exit(5);  // not reached
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
      << "child did not die of SIGKILL; exit status " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1);
}

inline bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

inline bool same_bits(const core::SensingReport& a, const core::SensingReport& b) {
  return same_bits(a.position.x, b.position.x) && same_bits(a.position.y, b.position.y) &&
         same_bits(a.position.z, b.position.z) && same_bits(a.sensed_at, b.sensed_at);
}

// Like ==, but also tells -0.0 from 0.0 and compares NaNs by payload.
inline bool same_bits(const core::Bundle& a, const core::Bundle& b) {
  return a.id == b.id && a.destination == b.destination && same_bits(a.created, b.created) &&
         same_bits(a.lifetime, b.lifetime) && same_bits(a.report, b.report);
}

inline ::testing::AssertionResult same_bundles(const std::vector<core::Bundle>& actual,
                                               const std::vector<core::Bundle>& expected) {
  if (actual.size() != expected.size()) {
    return ::testing::AssertionFailure() << actual.size() << " bundles, expected " << expected.size();
  }
  for (std::size_t i = 0; i < actual.size(); ++i) {
    if (!same_bits(actual[i], expected[i])) {
      return ::testing::AssertionFailure()
             << "bundle " << i << " is " << core::to_string(actual[i].id) << ", expected "
             << core::to_string(expected[i].id) << " (or a field differs)";
    }
  }
  return ::testing::AssertionSuccess();
}

// A bundle whose fields all derive from its id, so that any mix-up shows.
inline core::Bundle make_bundle(const std::string& origin, std::uint64_t seq, double created = 0.0,
                                double lifetime = std::numeric_limits<double>::infinity()) {
  core::Bundle b;
  b.id = {origin, seq};
  b.destination = "ground";
  b.created = created;
  b.lifetime = lifetime;
  const double s = static_cast<double>(seq);
  b.report = {{0.5 + s, 1000.25 - s, 0.125 * s}, created};
  return b;
}

}  // namespace covernet::test
