#pragma once
// The dashboard's fan-out point. Producers (the ground station's step loop,
// the monitor thread) publish events without waiting: publish() only appends
// to a queue. One worker thread numbers the events, folds them into the
// state, appends them to the event log (flushed per batch) and hands each
// client its frame through a bounded ClientQueue (a slow client is dropped to
// a fresh snapshot, never waited for).

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/dashboard/client_queue.hpp"
#include "core/dashboard/dashboard_event.hpp"
#include "core/dashboard/dashboard_state.hpp"

namespace covernet::core {

struct DashboardHubOptions {
  std::string mode = "live";           // "live" or "replay", shown by the page
  std::size_t client_capacity = 4096;  // frames a client may fall behind
  std::filesystem::path log_path;      // events.jsonl to write; empty: none
};

class DashboardHub {
 public:
  // Throws std::runtime_error naming the log path if it cannot be written.
  explicit DashboardHub(DashboardHubOptions options = {});
  // Applies and logs everything published, closes every client.
  ~DashboardHub();
  DashboardHub(const DashboardHub&) = delete;
  DashboardHub& operator=(const DashboardHub&) = delete;

  // Thread-safe and non-blocking (never waits for clients or the disk).
  void publish(std::string kind, double t, nlohmann::json fields = nlohmann::json::object());
  // Waits until every event published before the call is applied and sent.
  void flush();

  struct Subscription {
    std::shared_ptr<ClientQueue> queue;  // frames after the snapshot
    std::string snapshot_frame;          // the state as of subscribing
  };
  Subscription subscribe();
  void unsubscribe(const std::shared_ptr<ClientQueue>& queue);

  // The state now, as an SSE "snapshot" frame / as JSON text.
  std::string snapshot_frame() const;
  std::string state_json() const;
  std::size_t client_count() const;

 private:
  void work();

  DashboardHubOptions options_;
  std::ofstream log_;

  std::mutex ingest_mutex_;
  std::condition_variable ingest_ready_;
  std::condition_variable drained_;
  std::vector<DashboardEvent> ingest_;
  std::uint64_t published_ = 0;
  std::uint64_t applied_ = 0;
  bool stopping_ = false;

  mutable std::mutex state_mutex_;
  DashboardState state_;
  std::vector<std::shared_ptr<ClientQueue>> clients_;

  std::thread worker_;
};

}  // namespace covernet::core
