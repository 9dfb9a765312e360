#include "core/dtn/report_log.hpp"

#include <stdexcept>
#include <string_view>

#include "core/dtn/sqlite_database.hpp"

namespace covernet::core {

namespace {

// The rowid orders records by arrival (rows are never deleted). seq and the
// doubles are INTEGER bit patterns, exact both ways (see SqliteStatement).
constexpr std::string_view kCreateSql = R"sql(
CREATE TABLE report (
  arrival INTEGER PRIMARY KEY,
  origin TEXT NOT NULL,
  seq INTEGER NOT NULL,
  x_bits INTEGER NOT NULL,
  y_bits INTEGER NOT NULL,
  z_bits INTEGER NOT NULL,
  sensed_at_bits INTEGER NOT NULL,
  arrived_bits INTEGER NOT NULL,
  UNIQUE (origin, seq)
);
)sql";

constexpr SqliteSchema kSchema{ReportLog::kApplicationId, ReportLog::kSchemaVersion, "report log",
                               kCreateSql};

}  // namespace

struct ReportLog::Impl {
  explicit Impl(const std::filesystem::path& path)
      : db(path, kSchema),
        insert(db,
               "INSERT OR IGNORE INTO report (origin, seq, x_bits, y_bits, z_bits, "
               "sensed_at_bits, arrived_bits) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)"),
        find(db, "SELECT 1 FROM report WHERE origin = ?1 AND seq = ?2"),
        select_all(db,
                   "SELECT origin, seq, x_bits, y_bits, z_bits, sensed_at_bits, arrived_bits "
                   "FROM report ORDER BY arrival"),
        count(static_cast<std::size_t>(SqliteStatement(db, "SELECT count(*) FROM report").query_int64())) {}

  SqliteDatabase db;
  SqliteStatement insert;
  SqliteStatement find;
  SqliteStatement select_all;
  std::size_t count;
  std::size_t count_at_begin = 0;
  bool broken = false;  // a ROLLBACK failed: the connection's state is unknown

  void check_usable() const {
    if (broken) {
      throw std::runtime_error(db.path().string() + ": report log unusable: SQLite could not roll back");
    }
  }
};

ReportLog::ReportLog(const std::filesystem::path& path)
    : Batchable("report log"), impl_(std::make_unique<Impl>(path)) {}

ReportLog::~ReportLog() = default;

bool ReportLog::append(const BundleId& id, const SensingReport& report, double arrived) {
  impl_->check_usable();
  // Outside a batch its own transaction, through SqliteDatabase::commit so
  // that the store's seal counts it.
  const bool own_transaction = !in_batch();
  if (own_transaction) impl_->db.begin();
  std::int64_t inserted = 0;
  try {
    impl_->insert.bind_text(1, id.origin)
        .bind_uint64(2, id.seq)
        .bind_double_bits(3, report.position.x)
        .bind_double_bits(4, report.position.y)
        .bind_double_bits(5, report.position.z)
        .bind_double_bits(6, report.sensed_at)
        .bind_double_bits(7, arrived)
        .run();
    inserted = impl_->db.changes();  // before commit(), whose seal update changes a row too
    if (own_transaction) impl_->db.commit();
  } catch (...) {
    if (own_transaction && !impl_->db.rollback()) impl_->broken = true;
    throw;
  }
  if (inserted == 0) return false;  // the id was logged before
  ++impl_->count;
  return true;
}

bool ReportLog::contains(const BundleId& id) const {
  return impl_->find.bind_text(1, id.origin).bind_uint64(2, id.seq).has_row();
}

std::vector<LoggedReport> ReportLog::records() const {
  std::vector<LoggedReport> out;
  out.reserve(impl_->count);
  impl_->select_all.each_row([&](const SqliteStatement& row) {
    LoggedReport& r = out.emplace_back();
    r.id = {row.column_text(0), row.column_uint64(1)};
    r.report.position = {row.column_double_bits(2), row.column_double_bits(3), row.column_double_bits(4)};
    r.report.sensed_at = row.column_double_bits(5);
    r.arrived = row.column_double_bits(6);
  });
  return out;
}

std::size_t ReportLog::size() const { return impl_->count; }

const std::filesystem::path& ReportLog::path() const { return impl_->db.path(); }

void ReportLog::begin_batch() {
  impl_->check_usable();
  impl_->db.begin();
  impl_->count_at_begin = impl_->count;
}

void ReportLog::commit_batch() { impl_->db.commit(); }

void ReportLog::rollback_batch() noexcept {
  if (!impl_->db.rollback()) impl_->broken = true;
  impl_->count = impl_->count_at_begin;
}

}  // namespace covernet::core
