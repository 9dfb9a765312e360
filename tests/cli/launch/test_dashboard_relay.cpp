// DashboardRelay: a connection to the relay reaches the station's port named
// in the address file, bytes stream both ways as they come (as SSE needs),
// and a station not serving yet closes the connection. The station here is
// in the test's own namespace, which the relay recognises (no privilege).
#include "launch/dashboard_relay.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

namespace covernet::cli {
namespace {

namespace fs = std::filesystem;

sockaddr_in loopback(std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

int listening_socket(std::uint16_t& port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a = loopback(0);
  EXPECT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  EXPECT_EQ(listen(fd, 4), 0);
  socklen_t len = sizeof a;
  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  port = ntohs(a.sin_port);
  return fd;
}

int connect_to(std::uint16_t port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  const sockaddr_in a = loopback(port);
  EXPECT_EQ(connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a), 0);
  return fd;
}

// Reads until `n` bytes came or the peer closed.
std::string read_n(int fd, std::size_t n) {
  std::string out;
  char buffer[256];
  while (out.size() < n) {
    const ssize_t got = read(fd, buffer, std::min(sizeof buffer, n - out.size()));
    if (got <= 0) break;
    out.append(buffer, static_cast<std::size_t>(got));
  }
  return out;
}

void send_text(int fd, const std::string& s) {
  ASSERT_EQ(write(fd, s.data(), s.size()), static_cast<ssize_t>(s.size()));
}

struct Folder {
  fs::path path = fs::temp_directory_path() / ("covernet-relay-" + std::to_string(getpid()));
  Folder() { fs::create_directories(path); }
  ~Folder() { fs::remove_all(path); }
};

TEST(DashboardRelay, StreamsBothWaysToThePortTheStationWrote) {
  Folder dir;
  std::uint16_t station_port = 0;
  const int station = listening_socket(station_port);
  std::ofstream(dir.path / "address") << "http://127.0.0.1:" << station_port << "/\n";
  DashboardRelay relay({"127.0.0.1", 0}, "/proc/self/ns/net", dir.path / "address");
  const std::uint16_t relay_port = port_of_url(relay.url());
  ASSERT_NE(relay_port, 0);
  ASSERT_NE(relay_port, station_port);

  // The station answers each line it gets while the connection stays open.
  std::thread server([&] {
    const int c = accept(station, nullptr, nullptr);
    EXPECT_EQ(read_n(c, 4), "GET\n");
    send_text(c, "event: a\n\n");
    EXPECT_EQ(read_n(c, 5), "more\n");
    send_text(c, "event: b\n\n");
    close(c);
  });
  const int client = connect_to(relay_port);
  send_text(client, "GET\n");
  EXPECT_EQ(read_n(client, 10), "event: a\n\n");  // before the station closes: streamed
  send_text(client, "more\n");
  EXPECT_EQ(read_n(client, 10), "event: b\n\n");
  EXPECT_EQ(read_n(client, 1), "");  // the station closed, so does the relay
  server.join();
  close(client);
  close(station);
}

TEST(DashboardRelay, ClosesAConnectionWhileTheStationDoesNotServe) {
  Folder dir;
  DashboardRelay relay({"127.0.0.1", 0}, "/proc/self/ns/net", dir.path / "address");
  const int client = connect_to(port_of_url(relay.url()));
  EXPECT_EQ(read_n(client, 1), "");
  close(client);
}

TEST(DashboardRelay, ATakenPortFallsBackToAFreeOneAndABadAddressIsRefused) {
  Folder dir;
  std::uint16_t taken = 0;
  const int holder = listening_socket(taken);
  DashboardRelay relay({"127.0.0.1", taken}, "/proc/self/ns/net", dir.path / "address");
  EXPECT_NE(port_of_url(relay.url()), taken);
  EXPECT_NE(port_of_url(relay.url()), 0);
  close(holder);
  EXPECT_THROW(DashboardRelay({"not-an-address", 0}, "/proc/self/ns/net", dir.path / "address"),
               std::runtime_error);
}

TEST(DashboardRelay, PortOfUrl) {
  EXPECT_EQ(port_of_url("http://127.0.0.1:8470/"), 8470);
  EXPECT_EQ(port_of_url("http://[::1]:9000/"), 9000);
  EXPECT_EQ(port_of_url("http://127.0.0.1/"), 0);
  EXPECT_EQ(port_of_url("http://127.0.0.1:99999/"), 0);
}

}  // namespace
}  // namespace covernet::cli
