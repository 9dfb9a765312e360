#pragma once
// What one web client has yet to be sent, bounded: when a slow client falls
// `capacity` frames behind, its backlog is dropped and it is marked to get a
// fresh snapshot instead, so the producer never waits for it.

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

namespace covernet::core {

class ClientQueue {
 public:
  explicit ClientQueue(std::size_t capacity);

  // Never blocks. Returns false if the frame overflowed the queue (the
  // backlog is gone and the client needs a snapshot).
  bool push(std::string frame);

  struct Batch {
    bool needs_snapshot = false;  // the backlog was dropped: resend the state
    std::vector<std::string> frames;
  };
  // Waits up to `timeout` for frames (or a drop, or close) and takes them all.
  Batch take(std::chrono::milliseconds timeout);

  // Wakes a waiting take(); later takes return at once and empty.
  void close();
  bool closed() const;
  std::size_t dropped() const;  // times the backlog was dropped

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::string> frames_;
  bool needs_snapshot_ = false;
  bool closed_ = false;
  std::size_t dropped_ = 0;
};

}  // namespace covernet::core
