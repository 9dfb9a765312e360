#pragma once
// The ground station's persistent record of accepted sensing reports (docs/model.md#delay-tolerant-transport:
// every report counts exactly once), one SQLite file, same conventions and
// durability as SqliteBundleStore (see sqlite_database.hpp). A bundle id is
// logged at most once, so append() doubles as the ground station's duplicate
// filter, and it survives kill -9: records() after a restart gives back what was
// accepted, in arrival order.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "core/dtn/store_batch.hpp"
#include "core/step/bundle.hpp"

namespace covernet::core {

struct LoggedReport {
  BundleId id;
  SensingReport report;
  double arrived = 0.0;  // simulated time at which the ground station accepted it
  friend bool operator==(const LoggedReport&, const LoggedReport&) = default;
};

class ReportLog : public Batchable {
 public:
  // The appends made while it is open become durable together (core/dtn/store_batch.hpp).
  using Batch = StoreBatch;

  static constexpr std::int32_t kApplicationId = 0x434e524c;  // "CNRL"
  static constexpr std::int32_t kSchemaVersion = 1;

  // Opens the log at `path`, creating the file if absent. Throws
  // std::runtime_error, naming the path and quoting SQLite, if it cannot be
  // opened or locked, is corrupt or not a SQLite file, is not a covernet
  // report log, or has another schema version.
  explicit ReportLog(const std::filesystem::path& path);
  ~ReportLog();
  ReportLog(const ReportLog&) = delete;
  ReportLog& operator=(const ReportLog&) = delete;

  // Records an accepted report. Returns false, recording nothing, if `id` is
  // already in the log. Durable on return outside a batch. Throws
  // std::runtime_error if SQLite fails (nothing is recorded then).
  bool append(const BundleId& id, const SensingReport& report, double arrived);
  bool contains(const BundleId& id) const;
  // Every record, read back from the file, in the order append() accepted them.
  std::vector<LoggedReport> records() const;
  std::size_t size() const;

  const std::filesystem::path& path() const;

 private:
  void begin_batch() override;
  void commit_batch() override;
  void rollback_batch() noexcept override;

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace covernet::core
