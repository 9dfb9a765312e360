#include "core/dashboard/client_queue.hpp"

#include <iterator>
#include <stdexcept>

namespace covernet::core {

ClientQueue::ClientQueue(std::size_t capacity) : capacity_(capacity) {
  if (capacity == 0) throw std::invalid_argument("client queue capacity must be at least 1");
}

bool ClientQueue::push(std::string frame) {
  bool kept = true;
  {
    std::lock_guard lock(mutex_);
    if (closed_) return true;
    if (needs_snapshot_) return false;  // the snapshot it will get covers this frame
    if (frames_.size() >= capacity_) {
      frames_.clear();
      needs_snapshot_ = true;
      ++dropped_;
      kept = false;
    } else {
      frames_.push_back(std::move(frame));
    }
  }
  ready_.notify_one();
  return kept;
}

ClientQueue::Batch ClientQueue::take(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  ready_.wait_for(lock, timeout, [&] { return closed_ || needs_snapshot_ || !frames_.empty(); });
  Batch b;
  if (closed_) return b;
  b.needs_snapshot = needs_snapshot_;
  needs_snapshot_ = false;
  b.frames.assign(std::make_move_iterator(frames_.begin()), std::make_move_iterator(frames_.end()));
  frames_.clear();
  return b;
}

void ClientQueue::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  ready_.notify_all();
}

bool ClientQueue::closed() const {
  std::lock_guard lock(mutex_);
  return closed_;
}

std::size_t ClientQueue::dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

}  // namespace covernet::core
