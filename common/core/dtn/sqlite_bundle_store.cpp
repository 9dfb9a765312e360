#include "core/dtn/sqlite_bundle_store.hpp"

#include <cstdio>
#include <cstring>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/dtn/memory_bundle_store.hpp"
#include "core/dtn/sqlite_database.hpp"

namespace covernet::core {

namespace {

// seq and every double are stored as INTEGER bit patterns (see SqliteStatement),
// so a reload gives back exactly what was put, infinite lifetimes included.
constexpr std::string_view kCreateSql = R"sql(
CREATE TABLE held (
  origin TEXT NOT NULL,
  seq INTEGER NOT NULL,
  destination TEXT NOT NULL,
  created_bits INTEGER NOT NULL,
  lifetime_bits INTEGER NOT NULL,
  x_bits INTEGER NOT NULL,
  y_bits INTEGER NOT NULL,
  z_bits INTEGER NOT NULL,
  sensed_at_bits INTEGER NOT NULL,
  observation TEXT NOT NULL,  -- '' or a camera observation (observation_text)
  PRIMARY KEY (origin, seq)
) WITHOUT ROWID;
-- Every id ever taken into custody, held now or not.
CREATE TABLE seen (
  origin TEXT NOT NULL,
  seq INTEGER NOT NULL,
  PRIMARY KEY (origin, seq)
) WITHOUT ROWID;
-- The owning agent's behaviour state after its last committed step (one row).
CREATE TABLE agent_state (
  id INTEGER PRIMARY KEY CHECK (id = 0),
  state TEXT NOT NULL
);
)sql";

constexpr SqliteSchema kSchema{SqliteBundleStore::kApplicationId, SqliteBundleStore::kSchemaVersion,
                               "bundle store", kCreateSql};

// A camera observation as the bit patterns of its nine doubles in hex
// (t_begin t_end from.xyz to.xyz range): exact, like the *_bits columns.
std::string observation_text(const std::optional<CameraObservation>& o) {
  if (!o) return "";
  const double values[9] = {o->motion.t_begin, o->motion.t_end,  o->motion.from.x,
                            o->motion.from.y,  o->motion.from.z, o->motion.to.x,
                            o->motion.to.y,    o->motion.to.z,   o->range};
  std::string out;
  char buf[20];
  for (double v : values) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    std::snprintf(buf, sizeof buf, "%s%016llx", out.empty() ? "" : " ",
                  static_cast<unsigned long long>(bits));
    out += buf;
  }
  return out;
}

std::optional<CameraObservation> parse_observation(const std::string& text) {
  if (text.empty()) return std::nullopt;
  double values[9];
  std::istringstream in(text);
  for (double& v : values) {
    std::string word;
    if (!(in >> word)) throw std::runtime_error("bundle store: truncated camera observation '" + text + "'");
    const std::uint64_t bits = std::stoull(word, nullptr, 16);
    std::memcpy(&v, &bits, sizeof v);
  }
  return CameraObservation{
      MotionSegment{
          values[0], values[1], {values[2], values[3], values[4]}, {values[5], values[6], values[7]}},
      values[8]};
}

std::vector<Bundle> load_held(SqliteDatabase& db) {
  std::vector<Bundle> out;
  SqliteStatement select(db,
                         "SELECT origin, seq, destination, created_bits, lifetime_bits, x_bits, "
                         "y_bits, z_bits, sensed_at_bits, observation FROM held");
  select.each_row([&](const SqliteStatement& row) {
    Bundle& b = out.emplace_back();
    b.id = {row.column_text(0), row.column_uint64(1)};
    b.destination = row.column_text(2);
    b.created = row.column_double_bits(3);
    b.lifetime = row.column_double_bits(4);
    b.report.position = {row.column_double_bits(5), row.column_double_bits(6), row.column_double_bits(7)};
    b.report.sensed_at = row.column_double_bits(8);
    b.observation = parse_observation(row.column_text(9));
  });
  return out;
}

std::vector<BundleId> load_seen(SqliteDatabase& db) {
  std::vector<BundleId> out;
  SqliteStatement select(db, "SELECT origin, seq FROM seen");
  select.each_row([&](const SqliteStatement& row) {
    out.push_back({row.column_text(0), row.column_uint64(1)});
  });
  return out;
}

// Whether an operation's result means the store changed and SQLite must follow.
bool changed(bool accepted) { return accepted; }
bool changed(const std::vector<Bundle>& removed) { return !removed.empty(); }

}  // namespace

struct SqliteBundleStore::Impl {
  explicit Impl(const std::filesystem::path& path)
      : db(path, kSchema),
        insert_held(db,
                    "INSERT INTO held (origin, seq, destination, created_bits, lifetime_bits, "
                    "x_bits, y_bits, z_bits, sensed_at_bits, observation) VALUES (?1, ?2, ?3, ?4, ?5, "
                    "?6, ?7, ?8, ?9, ?10)"),
        insert_seen(db, "INSERT INTO seen (origin, seq) VALUES (?1, ?2)"),
        delete_held(db, "DELETE FROM held WHERE origin = ?1 AND seq = ?2"),
        upsert_state(db, "INSERT OR REPLACE INTO agent_state (id, state) VALUES (0, ?1)"),
        cache(load_held(db), load_seen(db)) {
    SqliteStatement select(db, "SELECT state FROM agent_state WHERE id = 0");
    select.each_row([&](const SqliteStatement& row) { cache.save_agent_state(row.column_text(0)); });
  }

  void insert(const Bundle& b) {
    insert_held.bind_text(1, b.id.origin)
        .bind_uint64(2, b.id.seq)
        .bind_text(3, b.destination)
        .bind_double_bits(4, b.created)
        .bind_double_bits(5, b.lifetime)
        .bind_double_bits(6, b.report.position.x)
        .bind_double_bits(7, b.report.position.y)
        .bind_double_bits(8, b.report.position.z)
        .bind_double_bits(9, b.report.sensed_at)
        .bind_text(10, observation_text(b.observation))
        .run();
    insert_seen.bind_text(1, b.id.origin).bind_uint64(2, b.id.seq).run();
  }

  void erase(const BundleId& id) { delete_held.bind_text(1, id.origin).bind_uint64(2, id.seq).run(); }

  void check_usable() const {
    if (broken) {
      throw std::runtime_error(db.path().string() + ": bundle store unusable: SQLite could not roll back");
    }
  }

  // Applies an operation to the cache, then `persist`s its result to SQLite if
  // it changed anything. Outside a batch that is one transaction, and a
  // failure undoes the cache change too.
  template <class CacheOp, class Persist>
  auto change(CacheOp cache_op, Persist persist) {
    check_usable();
    if (cache_batch) {
      if (batch_failed) {
        throw std::logic_error(db.path().string() +
                               ": an operation in this batch failed; it can only be rolled back");
      }
      auto result = cache_op();
      try {
        if (changed(result)) persist(result);
      } catch (...) {
        batch_failed = true;
        throw;
      }
      return result;
    }
    BundleStore::Batch undo(cache);
    auto result = cache_op();
    if (changed(result)) {
      db.begin();
      try {
        persist(result);
        db.commit();
      } catch (...) {
        if (!db.rollback()) broken = true;
        throw;
      }
    }
    undo.commit();
    return result;
  }

  SqliteDatabase db;
  SqliteStatement insert_held;
  SqliteStatement insert_seen;
  SqliteStatement delete_held;
  SqliteStatement upsert_state;
  MemoryBundleStore cache;                        // exactly what the file holds
  std::optional<BundleStore::Batch> cache_batch;  // open while our batch is
  bool batch_failed = false;
  bool broken = false;
};

SqliteBundleStore::SqliteBundleStore(const std::filesystem::path& path)
    : impl_(std::make_unique<Impl>(path)) {}

SqliteBundleStore::~SqliteBundleStore() = default;

bool SqliteBundleStore::put(const Bundle& bundle) {
  return impl_->change([&] { return impl_->cache.put(bundle); }, [&](bool) { impl_->insert(bundle); });
}

bool SqliteBundleStore::release(const BundleId& id) {
  return impl_->change([&] { return impl_->cache.release(id); }, [&](bool) { impl_->erase(id); });
}

std::vector<Bundle> SqliteBundleStore::expire(double now) {
  return impl_->change([&] { return impl_->cache.expire(now); },
                       [&](const std::vector<Bundle>& removed) {
                         for (const Bundle& b : removed) impl_->erase(b.id);
                       });
}

bool SqliteBundleStore::save_agent_state(const std::string& state) {
  return impl_->change([&] { return impl_->cache.save_agent_state(state); },
                       [&](bool) { impl_->upsert_state.bind_text(1, state).run(); });
}

std::optional<std::string> SqliteBundleStore::agent_state() const { return impl_->cache.agent_state(); }

bool SqliteBundleStore::contains(const BundleId& id) const { return impl_->cache.contains(id); }
bool SqliteBundleStore::seen(const BundleId& id) const { return impl_->cache.seen(id); }
std::vector<Bundle> SqliteBundleStore::held() const { return impl_->cache.held(); }
std::size_t SqliteBundleStore::size() const { return impl_->cache.size(); }
BundleStoreStats SqliteBundleStore::stats() const { return impl_->cache.stats(); }
const std::filesystem::path& SqliteBundleStore::path() const { return impl_->db.path(); }

void SqliteBundleStore::begin_batch() {
  impl_->check_usable();
  impl_->db.begin();
  try {
    impl_->cache_batch.emplace(impl_->cache);
  } catch (...) {
    impl_->db.rollback();
    throw;
  }
  impl_->batch_failed = false;
}

void SqliteBundleStore::commit_batch() {
  impl_->check_usable();
  if (impl_->batch_failed) {
    throw std::logic_error(impl_->db.path().string() +
                           ": an operation in this batch failed; it can only be rolled back");
  }
  impl_->db.commit();  // if this throws, the batch stays open and is rolled back
  impl_->cache_batch->commit();
  impl_->cache_batch.reset();
}

void SqliteBundleStore::rollback_batch() noexcept {
  if (!impl_->db.rollback()) impl_->broken = true;
  impl_->cache_batch.reset();  // undoes the cache's changes
  impl_->batch_failed = false;
}

}  // namespace covernet::core
