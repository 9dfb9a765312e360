// DashboardServer over a real loopback socket: the page and its assets, the
// state as JSON, the SSE stream (snapshot first, then events; a reconnect
// starts with a fresh snapshot), read-only, replay's recorded stream.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <httplib.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "core/dashboard/dashboard_hub.hpp"
#include "web/dashboard_server.hpp"

using covernet::core::DashboardHub;
using covernet::core::HttpAddress;
using covernet::web::DashboardServer;
using ::testing::HasSubstr;
using namespace std::chrono_literals;

namespace {
HttpAddress any_port() { return HttpAddress{"127.0.0.1", 0}; }

// Reads /events on a thread until `until` matches what arrived (or times out).
std::string read_stream(std::uint16_t port, const std::function<bool(const std::string&)>& until,
                        const std::function<void()>& while_connected = {}) {
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(5, 0);
  std::string got;
  bool acted = false;
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  client.Get("/events", [&](const char* data, std::size_t n) {
    got.append(data, n);
    if (!acted && while_connected && got.find("event: snapshot") != std::string::npos) {
      acted = true;
      while_connected();
    }
    return !until(got) && std::chrono::steady_clock::now() < deadline;
  });
  return got;
}
}  // namespace

TEST(DashboardServer, ServesThePageItsAssetsAndTheState) {
  DashboardHub hub;
  hub.publish("mscr", 3, {{"mscr", 0.5}, {"r", {0.5}}, {"delivered", 2}});
  hub.flush();
  DashboardServer server(hub);
  const HttpAddress bound = server.start(any_port());
  ASSERT_NE(bound.port, 0);
  httplib::Client client("127.0.0.1", bound.port);
  auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_THAT(page->body, HasSubstr("dashboard.js"));
  EXPECT_THAT(page->body, ::testing::Not(HasSubstr("http://")));  // nothing from the internet
  auto js = client.Get("/dashboard.js");
  ASSERT_TRUE(js);
  EXPECT_THAT(js->body, HasSubstr("function applyEvent"));
  EXPECT_THAT(js->get_header_value("Content-Type"), HasSubstr("javascript"));
  auto state = client.Get("/api/state");
  ASSERT_TRUE(state);
  const auto j = nlohmann::json::parse(state->body);
  EXPECT_EQ(j["mode"], "live");
  EXPECT_DOUBLE_EQ(j["mscr"]["mscr"].get<double>(), 0.5);
  EXPECT_EQ(client.Get("/api/events")->status, 404);  // live pages use /events
}

TEST(DashboardServer, IsReadOnly) {
  DashboardHub hub;
  DashboardServer server(hub);
  const HttpAddress bound = server.start(any_port());
  httplib::Client client("127.0.0.1", bound.port);
  auto r = client.Post("/api/state", "{}", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 405);
  EXPECT_EQ(client.Delete("/")->status, 405);
}

TEST(DashboardServer, StreamSendsASnapshotThenLiveEvents) {
  DashboardHub hub;
  hub.publish("counters", 1, {{"agent", "sn0"}, {"counters", {{"generated", 4}}}});
  hub.flush();
  DashboardServer server(hub);
  const HttpAddress bound = server.start(any_port());
  const std::string got = read_stream(
      bound.port, [](const std::string& s) { return s.find("\"kind\":\"end\"") != std::string::npos; },
      [&] { hub.publish("end", 2); });
  const auto snapshot = got.find("event: snapshot\nid: 1\ndata: ");
  const auto end = got.find("id: 2\ndata: {");
  ASSERT_NE(snapshot, std::string::npos) << got;
  ASSERT_NE(end, std::string::npos) << got;
  EXPECT_LT(snapshot, end);
  EXPECT_THAT(got, HasSubstr("retry: "));
  EXPECT_THAT(got.substr(snapshot), HasSubstr("\"generated\":4"));
}

TEST(DashboardServer, AReconnectingClientGetsAFreshSnapshot) {
  DashboardHub hub;
  DashboardServer server(hub);
  const HttpAddress bound = server.start(any_port());
  auto has_snapshot = [](const std::string& s) {
    return s.find("event: snapshot") != std::string::npos &&
           s.find("\n\n", s.find("event: snapshot")) != std::string::npos;
  };
  const std::string first = read_stream(bound.port, has_snapshot);
  EXPECT_THAT(first, HasSubstr("event: snapshot\nid: 0\n"));
  // While the browser is away, the mission goes on.
  for (int i = 0; i < 5; ++i) hub.publish("block", i, {{"col", i}, {"row", 0}});
  hub.flush();
  const std::string second = read_stream(bound.port, has_snapshot);
  EXPECT_THAT(second, HasSubstr("event: snapshot\nid: 5\n"));
  EXPECT_THAT(second, HasSubstr("[4,0,4.0]"));
  // The server let go of the clients that left.
  for (int i = 0; i < 50 && hub.client_count() > 0; ++i) {
    hub.publish("block", 10 + i, {{"col", 9}, {"row", 9}});  // a write notices the closed socket
    std::this_thread::sleep_for(100ms);
  }
  EXPECT_EQ(hub.client_count(), 0u);
}

TEST(DashboardServer, ReplayServesTheRecordedStream) {
  covernet::core::DashboardHubOptions o;
  o.mode = "replay";
  DashboardHub hub(o);
  DashboardServer server(hub, std::string(R"([{"seq":1,"kind":"end","t":0}])"));
  const HttpAddress bound = server.start(any_port());
  httplib::Client client("127.0.0.1", bound.port);
  auto r = client.Get("/api/events");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(nlohmann::json::parse(r->body)[0]["kind"], "end");
  EXPECT_EQ(nlohmann::json::parse(client.Get("/api/state")->body)["mode"], "replay");
}

TEST(DashboardServer, ATakenPortIsAnErrorUnlessFallingBack) {
  DashboardHub hub;
  DashboardServer first(hub);
  const HttpAddress taken = first.start(any_port());
  DashboardServer second(hub);
  EXPECT_THROW(second.start(taken), std::runtime_error);
  DashboardServer third(hub);
  const HttpAddress other = third.start(taken, /*fallback_to_any_port=*/true);
  EXPECT_NE(other.port, taken.port);
}
