#pragma once
// BundleStore kept in process memory: the reference for `covernet sim` and for
// tests. Nothing survives the process. A batch keeps an undo log so that a
// rollback restores the exact state (and stats) at its start.

#include <map>
#include <set>
#include <vector>

#include "core/dtn/bundle_store.hpp"

namespace covernet::core {

class MemoryBundleStore final : public BundleStore {
 public:
  MemoryBundleStore() = default;
  // Starts from a saved state: `held` in custody (their ids count as seen) and
  // the ids in `seen`. Duplicate ids in `held`: the first wins.
  MemoryBundleStore(const std::vector<Bundle>& held, const std::vector<BundleId>& seen);

  bool put(const Bundle& bundle) override;
  bool release(const BundleId& id) override;
  std::vector<Bundle> expire(double now) override;

  bool save_agent_state(const std::string& state) override;
  std::optional<std::string> agent_state() const override { return agent_state_; }

  bool contains(const BundleId& id) const override { return held_.contains(id); }
  bool seen(const BundleId& id) const override { return seen_.contains(id); }
  std::vector<Bundle> held() const override;
  std::size_t size() const override { return held_.size(); }
  BundleStoreStats stats() const override { return stats_; }

 private:
  void begin_batch() override;
  void commit_batch() override;
  void rollback_batch() noexcept override;

  // One change made inside a batch, undone in reverse order on rollback.
  struct Undo {
    bool was_put;  // true: forget the id entirely; false: the bundle was removed, put it back
    Bundle bundle;
  };

  std::map<BundleId, Bundle> held_;
  std::set<BundleId> seen_;
  BundleStoreStats stats_;
  std::vector<Undo> undo_;
  BundleStoreStats stats_at_begin_;
  std::optional<std::string> agent_state_;
  std::optional<std::string> agent_state_at_begin_;
};

}  // namespace covernet::core
