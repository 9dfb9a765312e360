#include "web/dashboard_server.hpp"

#include <httplib.h>
#include <sys/socket.h>

#include <chrono>
#include <stdexcept>

#include "core/dashboard/sse_frame.hpp"
#include "web/dashboard_assets.hpp"

namespace covernet::web {

namespace {
using namespace std::chrono_literals;

// How long a stream waits for an event before it sends a keep-alive comment
// (which is also how it notices a browser that went away).
constexpr auto kKeepAlive = 1000ms;

void no_cache(httplib::Response& res) { res.set_header("Cache-Control", "no-store"); }
}  // namespace

DashboardServer::DashboardServer(core::DashboardHub& hub, std::optional<std::string> replay_log)
    : hub_(hub),
      replay_log_(std::move(replay_log)),
      server_(std::make_unique<httplib::Server>()),
      stopping_(std::make_shared<std::atomic<bool>>(false)) {
  httplib::Server& s = *server_;
  // httplib's default also sets SO_REUSEPORT, which would let a second
  // mission's station share the port (and half the requests): address reuse
  // after a restart only.
  s.set_socket_options([](socket_t sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  s.Get("/", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(std::string(assets::index_html), "text/html; charset=utf-8");
  });
  s.Get("/dashboard.js", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(std::string(assets::dashboard_js), "text/javascript; charset=utf-8");
  });
  s.Get("/dashboard.css", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(std::string(assets::dashboard_css), "text/css; charset=utf-8");
  });
  s.Get("/api/state", [this](const httplib::Request&, httplib::Response& res) {
    no_cache(res);
    res.set_content(hub_.state_json(), "application/json");
  });
  s.Get("/api/events", [this](const httplib::Request&, httplib::Response& res) {
    no_cache(res);
    if (!replay_log_) {
      res.status = 404;
      res.set_content("the recorded stream is served by `covernet replay`; live pages use /events\n",
                      "text/plain");
      return;
    }
    res.set_content(*replay_log_, "application/json");
  });
  s.Get("/events", [this](const httplib::Request&, httplib::Response& res) {
    no_cache(res);
    res.set_header("X-Accel-Buffering", "no");
    auto sub = std::make_shared<core::DashboardHub::Subscription>(hub_.subscribe());
    auto stopping = stopping_;
    core::DashboardHub* hub_ptr = &hub_;
    res.set_chunked_content_provider(
        "text/event-stream",
        [sub, stopping, hub = hub_ptr, first = true](std::size_t, httplib::DataSink& sink) mutable {
          auto send = [&](const std::string& text) { return sink.write(text.data(), text.size()); };
          if (first) {
            first = false;
            return send(core::sse_retry(1000)) && send(sub->snapshot_frame);
          }
          if (stopping->load()) {
            sink.done();
            return true;
          }
          core::ClientQueue::Batch batch = sub->queue->take(kKeepAlive);
          if (sub->queue->closed()) {
            sink.done();
            return true;
          }
          // Fell too far behind: the backlog is gone, the state replaces it
          // (the page skips events its snapshot already holds, by seq).
          if (batch.needs_snapshot && !send(hub->snapshot_frame())) return false;
          for (const std::string& frame : batch.frames) {
            if (!send(frame)) return false;
          }
          if (batch.frames.empty() && !batch.needs_snapshot) return send(core::sse_comment("keep-alive"));
          return true;
        },
        [sub, hub = hub_ptr](bool) { hub->unsubscribe(sub->queue); });
  });
  // Read-only: nothing may change the mission from the page.
  auto refuse = [](const httplib::Request&, httplib::Response& res) {
    res.status = 405;
    res.set_content("the dashboard is read-only\n", "text/plain");
  };
  s.Post(".*", refuse);
  s.Put(".*", refuse);
  s.Delete(".*", refuse);
  s.Patch(".*", refuse);
}

DashboardServer::~DashboardServer() { stop(); }

core::HttpAddress DashboardServer::start(const core::HttpAddress& address, bool fallback_to_any_port) {
  core::HttpAddress bound = address;
  bool ok = false;
  if (address.port == 0) {
    const int port = server_->bind_to_any_port(address.host);
    ok = port > 0;
    bound.port = static_cast<std::uint16_t>(port);
  } else {
    ok = server_->bind_to_port(address.host, address.port);
    if (!ok && fallback_to_any_port) {
      const int port = server_->bind_to_any_port(address.host);
      ok = port > 0;
      bound.port = static_cast<std::uint16_t>(port);
    }
  }
  if (!ok)
    throw std::runtime_error("dashboard: cannot listen on " + address.host + ":" +
                             std::to_string(address.port));
  auto ended = std::make_shared<std::atomic<bool>>(false);
  thread_ = std::thread([this, ended] {
    server_->listen_after_bind();
    ended->store(true);
  });
  // httplib's stop() is a no-op until the loop runs: a stop right after start
  // would otherwise leave the thread listening and the join waiting forever.
  while (!server_->is_running() && !ended->load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return bound;
}

void DashboardServer::stop() {
  if (!thread_.joinable()) return;
  stopping_->store(true);
  server_->stop();
  thread_.join();
}

}  // namespace covernet::web
