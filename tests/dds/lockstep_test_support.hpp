#pragma once
// What the in-process lockstep restart tests share: the run's clock key, as
// the launcher would make it, and a temporary folder for the agents' logs.

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "dds/mac_key.hpp"

namespace covernet::test {

inline const dds::MacKey& lockstep_run_key() {
  static const dds::MacKey key = dds::MacKey::random();
  return key;
}

struct LockstepTempDir {
  LockstepTempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "covernet-lockstep-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp");
    path = pattern;
  }
  ~LockstepTempDir() { std::filesystem::remove_all(path); }
  LockstepTempDir(const LockstepTempDir&) = delete;
  LockstepTempDir& operator=(const LockstepTempDir&) = delete;
  std::filesystem::path path;
};

}  // namespace covernet::test
