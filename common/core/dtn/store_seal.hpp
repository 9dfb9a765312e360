#pragma once
// A store's seal: a small file beside each SQLite store (<store>.seal) that
// says which store this run folder created (a random identity) and how many
// commits it has made. The store keeps the same two values inside itself, so
// a restarting hop can tell its own store from a wiped, truncated, rolled
// back or replaced one instead of taking it for a fresh start.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace covernet::core {

// A store that is not what its run folder says it should hold; what() names
// the store and what is missing. Resuming from it would lose reports silently.
class DamagedStoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The exit code of an agent process whose store is damaged, so that the
// launcher stops the mission instead of restarting it into the same loss.
inline constexpr int kExitDamagedStore = 3;

struct SealRecord {
  std::string store_id;  // 16 hex digits
  std::uint64_t commits = 0;
};

class StoreSeal {
 public:
  // The seal of the store at `store_path`: "<store_path>.seal".
  static std::filesystem::path path_for(const std::filesystem::path& store_path);
  // The record in `seal_path`, nullopt if there is no such file. Throws
  // DamagedStoreError if it exists but is not a seal.
  static std::optional<SealRecord> read(const std::filesystem::path& seal_path);
  // A new random identity for a new store.
  static std::string new_store_id();

  // Writes `record` to `seal_path` (atomically) and keeps it open for update().
  StoreSeal(std::filesystem::path seal_path, const SealRecord& record);
  ~StoreSeal();
  StoreSeal(const StoreSeal&) = delete;
  StoreSeal& operator=(const StoreSeal&) = delete;

  // Records `commits` in place: one pwrite, no fsync. The page cache outlives
  // a killed process, which is the failure a restart recovers from.
  void update(std::uint64_t commits);
  const SealRecord& record() const { return record_; }

 private:
  std::filesystem::path path_;
  SealRecord record_;
  int fd_ = -1;
};

}  // namespace covernet::core
