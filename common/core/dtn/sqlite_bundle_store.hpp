#pragma once
// BundleStore persisted in one SQLite file per hop: everything held and every
// seen id survives kill -9 of the process (WAL, synchronous=NORMAL; reasoning
// in sqlite_database.hpp). Opening an existing file reloads it whole; reads
// are served from an in-memory copy, so only changes touch SQLite, through
// prepared statements reused for the store's lifetime. The process that opens
// the file owns it until the store is destroyed.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "core/dtn/bundle_store.hpp"

namespace covernet::core {

class SqliteBundleStore final : public BundleStore {
 public:
  static constexpr std::int32_t kApplicationId = 0x434e4253;  // "CNBS"
  static constexpr std::int32_t kSchemaVersion = 3;           // 3: camera observations

  // Opens the store at `path`, creating the file if absent (not its directory).
  // Throws std::runtime_error, naming the path and quoting SQLite, if it cannot
  // be opened or locked, is corrupt or not a SQLite file, is not a covernet
  // bundle store, or has another schema version.
  explicit SqliteBundleStore(const std::filesystem::path& path);
  ~SqliteBundleStore() override;

  // A SQLite failure while changing the store throws std::runtime_error.
  // Outside a batch the failed call then changed nothing; inside one, the
  // batch can only be rolled back (further changes and commit() throw
  // std::logic_error).
  bool put(const Bundle& bundle) override;
  bool release(const BundleId& id) override;
  std::vector<Bundle> expire(double now) override;

  bool save_agent_state(const std::string& state) override;
  std::optional<std::string> agent_state() const override;

  bool contains(const BundleId& id) const override;
  bool seen(const BundleId& id) const override;
  std::vector<Bundle> held() const override;
  std::size_t size() const override;
  BundleStoreStats stats() const override;

  const std::filesystem::path& path() const;

 private:
  void begin_batch() override;
  void commit_batch() override;
  void rollback_batch() noexcept override;

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace covernet::core
