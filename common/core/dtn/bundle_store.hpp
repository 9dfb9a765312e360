#pragma once
// Custody store of one DTN hop (docs/model.md#delay-tolerant-transport): the bundles this hop must keep until
// the next hop acknowledges custody, plus the id of every bundle it ever took
// custody of, so that a retransmitted duplicate is refused even after release.
//
// Durability: outside a batch every changing call is durable when it returns;
// inside a Batch, the batch's changes become durable together at commit() and
// vanish together otherwise. For a persistent store "durable" means it
// survives the process being killed at any instant (see sqlite_database.hpp).
// Not thread-safe.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/dtn/store_batch.hpp"
#include "core/step/bundle.hpp"

namespace covernet::core {

// Counted since the store object was created (not persisted); a Batch that is
// rolled back rolls them back too.
struct BundleStoreStats {
  std::size_t peak_held = 0;     // largest size() seen, starting from the size on opening
  std::uint64_t accepted = 0;    // put() calls that took custody
  std::uint64_t duplicates = 0;  // put() calls refused because the id was already seen
  std::uint64_t released = 0;    // release() calls that dropped a held bundle
  std::uint64_t expired = 0;     // bundles dropped by expire()
  friend bool operator==(const BundleStoreStats&, const BundleStoreStats&) = default;
};

class BundleStore : public Batchable {
 public:
  // One step's operations as one atomic, durable unit (see below).
  using Batch = StoreBatch;

  virtual ~BundleStore() = default;
  BundleStore(const BundleStore&) = delete;
  BundleStore& operator=(const BundleStore&) = delete;

  // Takes custody of a copy of `bundle`. Returns false, changing nothing but
  // stats().duplicates, if its id is held or was ever seen.
  virtual bool put(const Bundle& bundle) = 0;
  // The next hop acknowledged custody: drops the bundle and keeps its id as
  // seen. Returns false (a no-op) if the id is not held.
  virtual bool release(const BundleId& id) = 0;
  // Removes and returns, ordered by id, the held bundles that are expired at
  // `now` (Bundle::expired_at). Their ids stay seen.
  virtual std::vector<Bundle> expire(double now) = 0;

  // The owning agent's behaviour state (opaque text), kept in the same
  // transaction as the bundles so that a restarted agent resumes exactly
  // where its last committed step left it. Returns true (it always changes).
  virtual bool save_agent_state(const std::string& state) = 0;
  virtual std::optional<std::string> agent_state() const = 0;

  virtual bool contains(const BundleId& id) const = 0;  // held now
  virtual bool seen(const BundleId& id) const = 0;      // held now or ever taken custody of
  virtual std::vector<Bundle> held() const = 0;         // ordered by id
  virtual std::size_t size() const = 0;                 // held count
  virtual BundleStoreStats stats() const = 0;

 protected:
  BundleStore() : Batchable("bundle store") {}
};

// Makes a step's operations one atomic, durable unit (one SQLite transaction):
//
//   BundleStore::Batch batch(store);
//   store.put(a); store.release(b); store.expire(t);
//   batch.commit();
//
// Calls inside the batch see its changes at once. commit() makes them durable
// together; if the Batch is destroyed without commit() (an exception, or a
// deliberate abort) they are all undone, exactly as if the process had been
// killed before commit() (core/dtn/store_batch.hpp).

}  // namespace covernet::core
