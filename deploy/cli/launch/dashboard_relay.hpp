#pragma once
// Makes the ground station's page reachable from the host during `covernet
// run --netns`: listens on the user's --http address in the launcher's own
// namespace and relays every TCP connection to the station's loopback port
// inside the station's namespace (its socket is opened there by a thread that
// entered that namespace). Bytes pass through as they come, so SSE streams.

#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/dashboard/http_address.hpp"
#include "core/mission/agent_spec.hpp"
#include "netns/netns_plan.hpp"

namespace covernet::cli {

class DashboardRelay {
 public:
  // Binds `address` now (a taken port falls back to a free one, as the station
  // does); connections are relayed to the port named in `station_address_file`
  // (the URL the station writes once it serves), inside the namespace at
  // `station_netns`. Throws std::runtime_error if it cannot listen.
  DashboardRelay(const core::HttpAddress& address, std::filesystem::path station_netns,
                 std::filesystem::path station_address_file);
  ~DashboardRelay();
  DashboardRelay(const DashboardRelay&) = delete;
  DashboardRelay& operator=(const DashboardRelay&) = delete;

  // Where the host opens the page: the address actually bound.
  std::string url() const;

 private:
  void accept_loop();
  void relay(int client);
  int connect_to_station();

  core::HttpAddress bound_;
  std::filesystem::path station_netns_;
  std::filesystem::path station_address_file_;
  int listener_ = -1;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::vector<std::thread> connections_;
  std::thread acceptor_;
};

// A relay from the user's --http address (`http`) into the ground station's
// namespace of `plan`; the station writes its address into <run_dir>/dashboard/address.
std::unique_ptr<DashboardRelay> relay_into_station(const std::string& http,
                                                   const std::vector<core::AgentSpec>& agents,
                                                   const NetnsPlan& plan,
                                                   const std::filesystem::path& run_dir);

// The station's port in a URL "http://host:port/", or 0 if it has none.
std::uint16_t port_of_url(const std::string& url);

}  // namespace covernet::cli
