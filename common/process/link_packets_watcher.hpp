#pragma once
// Hands the ground station's dashboard the real packets per link of a
// `covernet run --netns` run: the launcher (which can see every namespace's
// nftables counters) keeps <run>/dashboard/link_packets.json current; this
// thread reads it twice a second and passes on what changed. Without --netns
// the file never appears and nothing is passed on.

#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "core/dashboard/link_packets.hpp"

namespace covernet::process {

class LinkPacketsWatcher {
 public:
  using Callback = std::function<void(const std::vector<core::LinkPackets>&)>;
  LinkPacketsWatcher(const std::filesystem::path& run_dir, Callback on_change);
  // Reads the file one last time, then stops.
  ~LinkPacketsWatcher();
  LinkPacketsWatcher(const LinkPacketsWatcher&) = delete;
  LinkPacketsWatcher& operator=(const LinkPacketsWatcher&) = delete;

 private:
  void read_once();

  std::filesystem::path path_;
  Callback on_change_;
  std::vector<core::LinkPackets> last_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace covernet::process
