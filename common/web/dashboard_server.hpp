#pragma once
// Serves the dashboard over HTTP from a DashboardHub: the page at `/` (and its
// script and style), the live stream at `/events` (server-sent events: a
// "snapshot" first, then every event; a reconnecting browser starts over
// with a fresh snapshot), the state at `/api/state`, and in replay mode the
// whole recorded stream at `/api/events`. Read-only: every other method and
// path is refused. Runs on its own threads; the hub never waits for it.

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "core/dashboard/dashboard_hub.hpp"
#include "core/dashboard/http_address.hpp"

namespace httplib {
class Server;
}

namespace covernet::web {

class DashboardServer {
 public:
  // replay_log: the recorded events as a JSON array, served at /api/events.
  DashboardServer(core::DashboardHub& hub, std::optional<std::string> replay_log = std::nullopt);
  ~DashboardServer();
  DashboardServer(const DashboardServer&) = delete;
  DashboardServer& operator=(const DashboardServer&) = delete;

  // Binds and starts serving; returns the bound address (port 0 picks one).
  // If the port is taken and `fallback_to_any_port`, a free one is used.
  // Throws std::runtime_error naming the address if it cannot bind.
  core::HttpAddress start(const core::HttpAddress& address, bool fallback_to_any_port = false);
  // Ends every stream and stops serving (also done by the destructor).
  void stop();

 private:
  core::DashboardHub& hub_;
  std::optional<std::string> replay_log_;
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  std::shared_ptr<std::atomic<bool>> stopping_;
};

}  // namespace covernet::web
