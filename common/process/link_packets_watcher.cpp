#include "process/link_packets_watcher.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

namespace covernet::process {

LinkPacketsWatcher::LinkPacketsWatcher(const std::filesystem::path& run_dir, Callback on_change)
    : path_(run_dir / core::kLinkPacketsFile), on_change_(std::move(on_change)) {
  thread_ = std::thread([this] {
    std::unique_lock lock(mutex_);
    while (!stop_) {
      wake_.wait_for(lock, std::chrono::milliseconds(500), [this] { return stop_; });
      read_once();
    }
  });
}

LinkPacketsWatcher::~LinkPacketsWatcher() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void LinkPacketsWatcher::read_once() {
  std::vector<core::LinkPackets> now;
  try {
    now = core::read_link_packets(path_);
  } catch (const std::exception& e) {
    spdlog::warn("dashboard: {}", e.what());
    return;
  }
  if (now.empty() || now == last_) return;
  last_ = now;
  on_change_(now);
}

}  // namespace covernet::process
