#include "core/dtn/sqlite_database.hpp"

#include <sqlite3.h>

#include <bit>
#include <cstdio>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace covernet::core {

namespace {

std::string hex32(std::int64_t value) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "0x%08llx",
                static_cast<unsigned long long>(static_cast<std::uint32_t>(value)));
  return buffer;
}

std::string message_for(sqlite3* db, std::string_view path, std::string_view what, int rc) {
  std::string message(path);
  message += ": ";
  message += what;
  message += ": ";
  message += db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
  const int primary = rc & 0xff;
  if (primary == SQLITE_BUSY) message += " (is another process using this file?)";
  if (db != nullptr && (primary == SQLITE_CANTOPEN || primary == SQLITE_IOERR || primary == SQLITE_FULL)) {
    if (const int error = sqlite3_system_errno(db); error != 0) {
      message += " (";
      message += std::strerror(error);
      message += ")";
    }
  }
  return message;
}

}  // namespace

// ---------------------------------------------------------------- database

SqliteDatabase::SqliteDatabase(std::filesystem::path path, const SqliteSchema& schema)
    : path_(std::move(path)) {
  const int flags = SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX | SQLITE_OPEN_EXRESCODE;
  const int rc = sqlite3_open_v2(path_.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = message_for(db_, path_.string(), "cannot open", rc);
    close();
    throw std::runtime_error(message);
  }
  try {
    open_checked(schema);
  } catch (...) {
    close();
    throw;
  }
}

SqliteDatabase::~SqliteDatabase() { close(); }

void SqliteDatabase::close() noexcept {
  begin_.reset();
  commit_.reset();
  rollback_.reset();
  count_commit_.reset();
  seal_.reset();
  // Statements must not outlive the database, so this closes at once; with
  // WAL in exclusive mode it checkpoints and removes the -wal file.
  sqlite3_close_v2(db_);
  db_ = nullptr;
}

void SqliteDatabase::open_checked(const SqliteSchema& schema) {
  const std::string kind(schema.kind);
  // Before anything is read, so that even the first read lock is kept.
  exec("PRAGMA locking_mode=EXCLUSIVE");

  // Identity first, read-only, so that a foreign file is never modified. The
  // first read is also where garbage shows up ("file is not a database").
  auto read_int = [&](const char* sql) {
    sqlite3_stmt* stmt = nullptr;
    int rc = sqlite3_prepare_v2(db_, sql, -1, &stmt, nullptr);
    if (rc == SQLITE_OK) rc = sqlite3_step(stmt);
    if (rc == SQLITE_ROW) {
      const std::int64_t value = sqlite3_column_int64(stmt, 0);
      sqlite3_finalize(stmt);
      return value;
    }
    const std::string message = message_for(db_, path_.string(), "cannot read it as a covernet " + kind, rc);
    sqlite3_finalize(stmt);
    // Locked is another process's store; anything else is an unreadable file.
    if ((rc & 0xff) == SQLITE_BUSY) throw std::runtime_error(message);
    throw DamagedStoreError(message);
  };
  const std::int64_t application_id = read_int("PRAGMA application_id");
  const std::int64_t version = read_int("PRAGMA user_version");
  const std::int64_t objects = read_int("SELECT count(*) FROM sqlite_master");
  const bool fresh = application_id == 0 && version == 0 && objects == 0;
  // Before anything is written: a wiped store must be left as it was found.
  const std::optional<SealRecord> expected = StoreSeal::read(StoreSeal::path_for(path_));
  if (expected && fresh) {
    throw DamagedStoreError(path_.string() + ": covernet " + kind + " is empty, but its seal " +
                            StoreSeal::path_for(path_).string() + " says store " + expected->store_id +
                            " had made " + std::to_string(expected->commits) +
                            " commit(s): the store was wiped or replaced, everything it held is lost");
  }
  if (!fresh) {
    if (application_id != schema.application_id) {
      throw std::runtime_error(path_.string() + ": not a covernet " + kind + " (SQLite application_id " +
                               hex32(application_id) + ", expected " + hex32(schema.application_id) + ")");
    }
    if (version != schema.version) {
      throw std::runtime_error(path_.string() + ": covernet " + kind + " has schema version " +
                               std::to_string(version) + "; this build reads version " +
                               std::to_string(schema.version));
    }
  }

  {
    SqliteStatement wal(*this, "PRAGMA journal_mode=WAL");
    std::string mode;
    wal.each_row([&](const SqliteStatement& row) { mode = row.column_text(0); });
    if (mode != "wal") {
      throw std::runtime_error(path_.string() + ": cannot use WAL journal mode (SQLite kept '" + mode + "')");
    }
  }
  exec("PRAGMA synchronous=NORMAL");

  begin_ = std::make_unique<SqliteStatement>(*this, "BEGIN IMMEDIATE");
  commit_ = std::make_unique<SqliteStatement>(*this, "COMMIT");
  rollback_ = std::make_unique<SqliteStatement>(*this, "ROLLBACK");

  if (!fresh) check_integrity(kind);
  if (fresh) {
    // The seal row goes in with the schema: a file without it was made elsewhere.
    begin();
    try {
      exec(schema.create_sql);
      exec("CREATE TABLE covernet_seal (store_id TEXT NOT NULL, commits INTEGER NOT NULL)");
      exec("INSERT INTO covernet_seal VALUES ('" + StoreSeal::new_store_id() + "', 0)");
      exec("PRAGMA application_id=" + std::to_string(schema.application_id));
      exec("PRAGMA user_version=" + std::to_string(schema.version));
      commit_->run();
    } catch (...) {
      rollback();
      throw;
    }
  }
  open_seal(fresh, expected, kind);
}

void SqliteDatabase::check_integrity(const std::string& kind) {
  // After a crash this is where a torn or overwritten page shows up, before
  // the store is resumed from.
  std::string problems;
  try {
    SqliteStatement check(*this, "PRAGMA integrity_check(5)");
    check.each_row([&](const SqliteStatement& row) {
      const std::string line = row.column_text(0);
      if (line != "ok") problems += (problems.empty() ? "" : "; ") + line;
    });
  } catch (const std::runtime_error& e) {  // e.g. "database disk image is malformed"
    throw DamagedStoreError(e.what());
  }
  if (!problems.empty()) {
    throw DamagedStoreError(path_.string() + ": covernet " + kind +
                            " fails SQLite's integrity check: " + problems);
  }
}

void SqliteDatabase::open_seal(bool fresh, const std::optional<SealRecord>& expected,
                               const std::string& kind) {
  const std::filesystem::path seal_path = StoreSeal::path_for(path_);
  const std::string store = path_.string() + ": covernet " + kind;
  std::optional<SealRecord> held;
  {
    SqliteStatement table(*this, "SELECT count(*) FROM sqlite_master WHERE name = 'covernet_seal'");
    if (table.query_int64() > 0) {
      SqliteStatement row(*this, "SELECT store_id, commits FROM covernet_seal");
      row.each_row([&](const SqliteStatement& r) {
        held = SealRecord{r.column_text(0), r.column_uint64(1)};
      });
    }
  }
  if (expected && !held) {
    throw DamagedStoreError(store + " carries no seal, but " + seal_path.string() +
                            " says it should be store " + expected->store_id + " with " +
                            std::to_string(expected->commits) +
                            " commit(s): it was replaced by another file");
  }
  // A store with no commit yet may have been cut off before its seal was written.
  if (!expected && !fresh && !(held && held->commits == 0)) {
    throw DamagedStoreError(store + " has no seal beside it (" + seal_path.string() +
                            " is missing): cannot tell whether it is the store this run folder made");
  }
  if (expected && held->store_id != expected->store_id) {
    throw DamagedStoreError(store + " is store " + held->store_id + ", but its seal " + seal_path.string() +
                            " says store " + expected->store_id + ": it was replaced by another store");
  }
  if (expected && held->commits < expected->commits) {
    throw DamagedStoreError(store + " holds " + std::to_string(held->commits) + " commit(s), but its seal " +
                            seal_path.string() + " says " + std::to_string(expected->commits) +
                            ": the last " + std::to_string(expected->commits - held->commits) +
                            " commit(s) were lost (truncated, or an older copy put back)");
  }
  commits_ = held->commits;
  // One commit ahead of the seal is a kill between COMMIT and the seal's update.
  seal_ = std::make_unique<StoreSeal>(seal_path, SealRecord{held->store_id, commits_});
  count_commit_ = std::make_unique<SqliteStatement>(*this, "UPDATE covernet_seal SET commits = commits + 1");
}

void SqliteDatabase::exec(std::string_view sql) {
  const std::string text(sql);
  const int rc = sqlite3_exec(db_, text.c_str(), nullptr, nullptr, nullptr);
  if (rc != SQLITE_OK) fail("executing \"" + text + "\"", rc);
}

void SqliteDatabase::begin() { begin_->run(); }
void SqliteDatabase::commit() {
  count_commit_->run();
  commit_->run();
  seal_->update(++commits_);
}

bool SqliteDatabase::rollback() noexcept {
  if (!in_transaction()) return true;  // e.g. a failed COMMIT that SQLite already undid
  try {
    rollback_->run();
    return true;
  } catch (...) {
    return false;
  }
}

bool SqliteDatabase::in_transaction() const { return sqlite3_get_autocommit(db_) == 0; }

std::int64_t SqliteDatabase::changes() const { return sqlite3_changes64(db_); }

void SqliteDatabase::fail(std::string_view what, int rc) const {
  throw std::runtime_error(message_for(db_, path_.string(), what, rc));
}

// --------------------------------------------------------------- statement

SqliteStatement::SqliteStatement(SqliteDatabase& db, std::string_view sql) : db_(&db) {
  const int rc = sqlite3_prepare_v3(db.handle(), sql.data(), static_cast<int>(sql.size()),
                                    SQLITE_PREPARE_PERSISTENT, &stmt_, nullptr);
  if (rc != SQLITE_OK) {
    sqlite3_finalize(stmt_);
    db.fail("preparing \"" + std::string(sql) + "\"", rc);
  }
}

SqliteStatement::~SqliteStatement() { sqlite3_finalize(stmt_); }

void SqliteStatement::check_bind(int rc, int index) {
  if (rc != SQLITE_OK) {
    db_->fail("binding parameter " + std::to_string(index) + " of \"" + sqlite3_sql(stmt_) + "\"", rc);
  }
}

SqliteStatement& SqliteStatement::bind_int64(int index, std::int64_t value) {
  check_bind(sqlite3_bind_int64(stmt_, index, value), index);
  return *this;
}

SqliteStatement& SqliteStatement::bind_uint64(int index, std::uint64_t value) {
  return bind_int64(index, static_cast<std::int64_t>(value));  // modular, exact both ways
}

SqliteStatement& SqliteStatement::bind_double_bits(int index, double value) {
  return bind_int64(index, std::bit_cast<std::int64_t>(value));
}

SqliteStatement& SqliteStatement::bind_text(int index, std::string_view text) {
  // A null pointer would bind SQL NULL, so an empty view gets a real (empty) string.
  const char* data = text.data() != nullptr ? text.data() : "";
  check_bind(sqlite3_bind_text(stmt_, index, data, static_cast<int>(text.size()), SQLITE_TRANSIENT), index);
  return *this;
}

bool SqliteStatement::step_row() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  const std::string message = message_for(db_->handle(), db_->path().string(),
                                          "running \"" + std::string(sqlite3_sql(stmt_)) + "\"", rc);
  reset();
  throw std::runtime_error(message);
}

void SqliteStatement::run() {
  const ResetOnExit guard{this};
  while (step_row()) {
  }
}

bool SqliteStatement::has_row() {
  const ResetOnExit guard{this};
  return step_row();
}

std::int64_t SqliteStatement::query_int64() {
  const ResetOnExit guard{this};
  if (!step_row()) {
    throw std::runtime_error(db_->path().string() + ": \"" + sqlite3_sql(stmt_) + "\" returned no row");
  }
  return column_int64(0);
}

void SqliteStatement::reset() noexcept { sqlite3_reset(stmt_); }

std::int64_t SqliteStatement::column_int64(int index) const { return sqlite3_column_int64(stmt_, index); }

std::uint64_t SqliteStatement::column_uint64(int index) const {
  return static_cast<std::uint64_t>(column_int64(index));
}

double SqliteStatement::column_double_bits(int index) const {
  return std::bit_cast<double>(column_int64(index));
}

std::string SqliteStatement::column_text(int index) const {
  const auto* text = sqlite3_column_text(stmt_, index);
  const int bytes = sqlite3_column_bytes(stmt_, index);  // after column_text, as SQLite asks
  if (text == nullptr) return {};
  return std::string(reinterpret_cast<const char*>(text), static_cast<std::size_t>(bytes));
}

}  // namespace covernet::core
