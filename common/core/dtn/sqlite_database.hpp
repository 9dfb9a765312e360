#pragma once
// The one place that knows SQLite. SqliteDatabase opens a file with covernet's
// pragmas and checks that it is the kind of file the caller expects;
// SqliteStatement is a statement compiled once and reused. Every failure throws
// std::runtime_error naming the file and quoting SQLite's message.
//
// Pragmas, and why they give "survives kill -9":
//  - journal_mode=WAL: a commit appends the transaction's pages to the -wal
//    file with write(2) and returns; readers and recovery ignore frames
//    without a commit record, so an interrupted transaction vanishes whole.
//  - synchronous=NORMAL: no fsync at commit, only at checkpoints. Data handed
//    to write(2) lives in the kernel page cache, which outlives the process, so
//    a killed process loses nothing it committed. FULL (fsync per commit) adds
//    protection only against an OS crash or power loss, which we do not
//    promise; in that case NORMAL may lose the last commits but never corrupts
//    the file.
//  - locking_mode=EXCLUSIVE: one process owns the file while it is open (a
//    second opener fails with "database is locked"), and no -shm file is used.
//    The OS drops the lock when the owner dies, so a restart reopens cleanly.
//
// Every store is sealed (store_seal.hpp): a covernet_seal table inside it and
// a <file>.seal beside it hold the store's identity and its commit count, and
// an existing store is integrity-checked on open. A store that is empty,
// replaced, truncated or rolled back while its seal says otherwise throws
// DamagedStoreError naming what was lost, instead of being resumed.
//
// Not thread-safe: one connection belongs to one thread at a time.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/dtn/store_seal.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace covernet::core {

class SqliteStatement;

// Identity and layout of one kind of covernet file.
struct SqliteSchema {
  std::int32_t application_id = 0;  // PRAGMA application_id: which kind of file
  std::int32_t version = 0;         // PRAGMA user_version: layout of that kind, > 0
  std::string_view kind;            // for messages, e.g. "bundle store"
  std::string_view create_sql;      // run once, in one transaction, on a new empty file
};

class SqliteDatabase {
 public:
  // Opens `path`, creating it if absent. A new or empty file gets the schema;
  // an existing one must carry schema.application_id and schema.version.
  // Throws std::runtime_error if the file cannot be opened or locked, is not a
  // SQLite database, is some other database, or has another schema version;
  // DamagedStoreError if it does not match its seal or fails integrity_check.
  SqliteDatabase(std::filesystem::path path, const SqliteSchema& schema);
  ~SqliteDatabase();
  SqliteDatabase(const SqliteDatabase&) = delete;
  SqliteDatabase& operator=(const SqliteDatabase&) = delete;

  const std::filesystem::path& path() const { return path_; }
  sqlite3* handle() const { return db_; }

  // Runs SQL text (one or more statements) whose results are not needed.
  void exec(std::string_view sql);

  // Explicit transactions (BEGIN IMMEDIATE / COMMIT / ROLLBACK). Outside one,
  // every statement commits on its own.
  void begin();
  void commit();
  // Returns false if SQLite could not roll back; the connection is then in an
  // unknown state and should no longer be used. A no-op outside a transaction.
  bool rollback() noexcept;
  bool in_transaction() const;

  // Rows changed by the most recent INSERT, UPDATE or DELETE.
  std::int64_t changes() const;

  // Throws std::runtime_error: "<path>: <what>: <SQLite's message>".
  [[noreturn]] void fail(std::string_view what, int rc) const;

 private:
  void open_checked(const SqliteSchema& schema);
  void check_integrity(const std::string& kind);
  // Checks the file against its seal (creating both for a new file).
  void open_seal(bool fresh, const std::optional<SealRecord>& expected, const std::string& kind);
  void close() noexcept;

  std::filesystem::path path_;
  sqlite3* db_ = nullptr;
  std::unique_ptr<SqliteStatement> begin_;
  std::unique_ptr<SqliteStatement> commit_;
  std::unique_ptr<SqliteStatement> rollback_;
  std::unique_ptr<SqliteStatement> count_commit_;
  std::unique_ptr<StoreSeal> seal_;
  std::uint64_t commits_ = 0;
};

// A prepared statement, compiled once and reused: bind parameters (1-based, as
// in SQL), then run() or read rows (columns 0-based). Must not outlive its
// database. 64-bit unsigned values and doubles are stored as INTEGER bit
// patterns so that they come back bit for bit: SQLite's REAL affinity turns
// -0.0 into 0 and binds NaN as NULL, and INTEGER is signed.
class SqliteStatement {
 public:
  SqliteStatement(SqliteDatabase& db, std::string_view sql);
  ~SqliteStatement();
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;

  SqliteStatement& bind_int64(int index, std::int64_t value);
  SqliteStatement& bind_uint64(int index, std::uint64_t value);
  SqliteStatement& bind_double_bits(int index, double value);
  SqliteStatement& bind_text(int index, std::string_view text);

  // Executes to completion, discarding any rows, and resets.
  void run();
  // Executes and reports whether it produced a row; resets.
  bool has_row();
  // First column of the first row as an integer (count(*), pragmas); resets.
  // Throws std::runtime_error if there is no row.
  std::int64_t query_int64();
  // Calls fn(*this) for every row, then resets (also when fn throws).
  template <class RowFn>
  void each_row(RowFn&& fn) {
    const ResetOnExit guard{this};
    while (step_row()) fn(*this);
  }

  std::int64_t column_int64(int index) const;
  std::uint64_t column_uint64(int index) const;
  double column_double_bits(int index) const;
  std::string column_text(int index) const;

  void reset() noexcept;

 private:
  struct ResetOnExit {
    SqliteStatement* statement;
    ~ResetOnExit() { statement->reset(); }
  };
  // True with a row ready; false when done. Throws (after reset) on error.
  bool step_row();
  void check_bind(int rc, int index);

  SqliteDatabase* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

}  // namespace covernet::core
