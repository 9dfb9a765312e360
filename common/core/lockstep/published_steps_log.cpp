#include "core/lockstep/published_steps_log.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/dtn/sqlite_database.hpp"

namespace covernet::core {

namespace {

// Per step, one row per envelope (position 0, 1, ...) plus the report at
// position -1. Bytes are stored as hex text: they contain NULs.
constexpr std::string_view kCreateSql = R"sql(
CREATE TABLE logged (
  step INTEGER NOT NULL,
  position INTEGER NOT NULL,
  bytes TEXT NOT NULL,
  PRIMARY KEY (step, position)
);
)sql";

constexpr SqliteSchema kSchema{PublishedStepsLog::kApplicationId, PublishedStepsLog::kSchemaVersion,
                               "published-steps log", kCreateSql};

std::string to_hex(const std::string& bytes) {
  static constexpr char digits[] = "0123456789abcdef";
  std::string out;
  out.reserve(bytes.size() * 2);
  for (const char c : bytes) {
    const auto b = static_cast<unsigned char>(c);
    out.push_back(digits[b >> 4]);
    out.push_back(digits[b & 0xf]);
  }
  return out;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

std::string from_hex(const std::string& hex, const std::filesystem::path& path) {
  if (hex.size() % 2 != 0) throw std::runtime_error(path.string() + ": published-steps log: odd hex length");
  std::string out(hex.size() / 2, '\0');
  for (std::size_t i = 0; i < out.size(); ++i) {
    const int hi = hex_digit(hex[2 * i]);
    const int lo = hex_digit(hex[2 * i + 1]);
    if (hi < 0 || lo < 0) throw std::runtime_error(path.string() + ": published-steps log: not hex");
    out[i] = static_cast<char>(hi * 16 + lo);
  }
  return out;
}

}  // namespace

struct PublishedStepsLog::Impl {
  explicit Impl(const std::filesystem::path& path)
      : db(path, kSchema),
        // Steps are stored as INTEGER bit patterns, so compare them only for equality.
        steps(db, "SELECT DISTINCT step FROM logged"),
        forget(db, "DELETE FROM logged WHERE step = ?1"),
        insert(db, "INSERT INTO logged (step, position, bytes) VALUES (?1, ?2, ?3)"),
        select_all(db, "SELECT step, position, bytes FROM logged ORDER BY rowid") {}
  SqliteDatabase db;
  SqliteStatement steps;
  SqliteStatement forget;
  SqliteStatement insert;
  SqliteStatement select_all;

  std::vector<std::uint64_t> logged_steps() {
    std::vector<std::uint64_t> out;
    steps.each_row([&](const SqliteStatement& row) { out.push_back(row.column_uint64(0)); });
    std::sort(out.begin(), out.end());
    return out;
  }
};

PublishedStepsLog::PublishedStepsLog(const std::filesystem::path& path)
    : impl_(std::make_unique<Impl>(path)) {}

PublishedStepsLog::~PublishedStepsLog() = default;

void PublishedStepsLog::save(const LoggedStep& step) {
  impl_->db.begin();
  try {
    std::vector<std::uint64_t> old = impl_->logged_steps();
    if (!old.empty() && step.step < old.back()) {
      throw std::logic_error(impl_->db.path().string() + ": step " + std::to_string(step.step) +
                             " is older than the logged step " + std::to_string(old.back()));
    }
    if (!old.empty() && step.step == old.back()) {
      // A step run again after a restart: its first version never counted.
      impl_->forget.bind_uint64(1, step.step).run();
      old.pop_back();
    }
    while (old.size() + 1 > kStepsKept) {
      impl_->forget.bind_uint64(1, old.front()).run();
      old.erase(old.begin());
    }
    impl_->insert.bind_uint64(1, step.step).bind_int64(2, -1).bind_text(3, to_hex(step.report)).run();
    for (std::size_t i = 0; i < step.envelopes.size(); ++i) {
      impl_->insert.bind_uint64(1, step.step)
          .bind_int64(2, static_cast<std::int64_t>(i))
          .bind_text(3, to_hex(step.envelopes[i]))
          .run();
    }
    impl_->db.commit();
  } catch (...) {
    impl_->db.rollback();
    throw;
  }
}

std::vector<LoggedStep> PublishedStepsLog::load() const {
  std::map<std::uint64_t, LoggedStep> by_step;
  std::map<std::uint64_t, std::map<std::int64_t, std::string>> envelopes;
  impl_->select_all.each_row([&](const SqliteStatement& row) {
    const std::uint64_t step = row.column_uint64(0);
    const std::int64_t position = row.column_int64(1);
    std::string bytes = from_hex(row.column_text(2), impl_->db.path());
    LoggedStep& logged = by_step[step];
    logged.step = step;
    if (position < 0) {
      logged.report = std::move(bytes);
    } else {
      envelopes[step][position] = std::move(bytes);
    }
  });
  std::vector<LoggedStep> out;
  for (auto& [step, logged] : by_step) {
    for (auto& [position, bytes] : envelopes[step]) logged.envelopes.push_back(std::move(bytes));
    out.push_back(std::move(logged));
  }
  return out;
}

}  // namespace covernet::core
