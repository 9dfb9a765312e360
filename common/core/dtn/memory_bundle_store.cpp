#include "core/dtn/memory_bundle_store.hpp"

#include <algorithm>
#include <utility>

namespace covernet::core {

MemoryBundleStore::MemoryBundleStore(const std::vector<Bundle>& held, const std::vector<BundleId>& seen)
    : seen_(seen.begin(), seen.end()) {
  for (const Bundle& b : held) {
    held_.emplace(b.id, b);
    seen_.insert(b.id);
  }
  stats_.peak_held = held_.size();
}

bool MemoryBundleStore::put(const Bundle& bundle) {
  if (seen_.contains(bundle.id)) {
    ++stats_.duplicates;
    return false;
  }
  if (in_batch()) undo_.push_back({true, bundle});
  held_.emplace(bundle.id, bundle);
  seen_.insert(bundle.id);
  ++stats_.accepted;
  stats_.peak_held = std::max(stats_.peak_held, held_.size());
  return true;
}

bool MemoryBundleStore::release(const BundleId& id) {
  const auto it = held_.find(id);
  if (it == held_.end()) return false;
  if (in_batch()) undo_.push_back({false, it->second});
  held_.erase(it);
  ++stats_.released;
  return true;
}

std::vector<Bundle> MemoryBundleStore::expire(double now) {
  std::vector<Bundle> gone;
  for (auto it = held_.begin(); it != held_.end();) {
    if (!it->second.expired_at(now)) {
      ++it;
      continue;
    }
    if (in_batch()) undo_.push_back({false, it->second});
    gone.push_back(std::move(it->second));
    it = held_.erase(it);
  }
  stats_.expired += gone.size();
  return gone;
}

std::vector<Bundle> MemoryBundleStore::held() const {
  std::vector<Bundle> out;
  out.reserve(held_.size());
  for (const auto& [id, bundle] : held_) out.push_back(bundle);
  return out;
}

bool MemoryBundleStore::save_agent_state(const std::string& state) {
  agent_state_ = state;
  return true;
}

void MemoryBundleStore::begin_batch() {
  undo_.clear();
  stats_at_begin_ = stats_;
  agent_state_at_begin_ = agent_state_;
}

void MemoryBundleStore::commit_batch() { undo_.clear(); }

void MemoryBundleStore::rollback_batch() noexcept {
  // Erasures, and re-insertions of entries that existed at begin_batch(); only
  // an out-of-memory re-insertion could throw, and that terminates.
  for (auto it = undo_.rbegin(); it != undo_.rend(); ++it) {
    if (it->was_put) {
      held_.erase(it->bundle.id);
      seen_.erase(it->bundle.id);
    } else {
      held_.emplace(it->bundle.id, std::move(it->bundle));
    }
  }
  undo_.clear();
  stats_ = stats_at_begin_;
  agent_state_ = agent_state_at_begin_;
}

}  // namespace covernet::core
