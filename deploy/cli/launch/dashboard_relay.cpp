#include "launch/dashboard_relay.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sched.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace covernet::cli {

namespace {

constexpr int kPollMs = 200;

sockaddr_in ipv4(const std::string& host, std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  if (inet_pton(AF_INET, host.c_str(), &a.sin_addr) != 1) {
    throw std::runtime_error("--http: " + host + " is not an IPv4 address");
  }
  return a;
}

int listen_on(const core::HttpAddress& at, std::uint16_t port) {
  const sockaddr_in a = ipv4(at.host, port);
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw std::runtime_error(std::string("dashboard relay: socket: ") + std::strerror(errno));
  const int one = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0 || listen(fd, 16) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

std::uint16_t bound_port(int fd) {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  return ntohs(a.sin_port);
}

// Copies what `from` has to `to`; false once either side is closed.
bool pump(int from, int to) {
  char buffer[16384];
  const ssize_t n = read(from, buffer, sizeof buffer);
  if (n <= 0) return false;
  for (ssize_t sent = 0; sent < n;) {
    const ssize_t w = send(to, buffer + sent, static_cast<std::size_t>(n - sent), MSG_NOSIGNAL);
    if (w <= 0) return false;
    sent += w;
  }
  return true;
}

}  // namespace

std::unique_ptr<DashboardRelay> relay_into_station(const std::string& http,
                                                   const std::vector<core::AgentSpec>& agents,
                                                   const NetnsPlan& plan,
                                                   const std::filesystem::path& run_dir) {
  std::string station;
  for (const core::AgentSpec& a : agents) {
    if (a.role == "ground_station") station = a.id;
  }
  if (station.empty()) throw std::runtime_error("dashboard relay: the mission has no ground station");
  return std::make_unique<DashboardRelay>(core::parse_http_address(http),
                                          std::filesystem::path("/run/netns") / plan.host(station).netns,
                                          run_dir / "dashboard" / "address");
}

std::uint16_t port_of_url(const std::string& url) {
  const std::size_t scheme = url.find("://");
  std::size_t host = scheme == std::string::npos ? 0 : scheme + 3;
  if (host < url.size() && url[host] == '[') host = url.find(']', host);  // an IPv6 address has colons
  if (host == std::string::npos) return 0;
  const std::size_t colon = url.find(':', host);
  if (colon == std::string::npos) return 0;
  unsigned long port = 0;
  std::size_t i = colon + 1;
  for (; i < url.size() && url[i] >= '0' && url[i] <= '9'; ++i)
    port = port * 10 + static_cast<unsigned long>(url[i] - '0');
  return i == colon + 1 || port > 65535 ? 0 : static_cast<std::uint16_t>(port);
}

DashboardRelay::DashboardRelay(const core::HttpAddress& address, std::filesystem::path station_netns,
                               std::filesystem::path station_address_file)
    : bound_(address),
      station_netns_(std::move(station_netns)),
      station_address_file_(std::move(station_address_file)) {
  listener_ = listen_on(address, address.port);
  if (listener_ < 0 && address.port != 0) listener_ = listen_on(address, 0);
  if (listener_ < 0) {
    throw std::runtime_error("dashboard relay: cannot listen on " + address.host + ": " +
                             std::strerror(errno));
  }
  bound_.port = bound_port(listener_);
  acceptor_ = std::thread([this] { accept_loop(); });
}

DashboardRelay::~DashboardRelay() {
  stop_ = true;
  acceptor_.join();
  close(listener_);
  std::lock_guard lock(mutex_);
  for (std::thread& t : connections_) t.join();
}

std::string DashboardRelay::url() const { return bound_.url(); }

void DashboardRelay::accept_loop() {
  while (!stop_) {
    pollfd p{listener_, POLLIN, 0};
    if (poll(&p, 1, kPollMs) <= 0) continue;
    const int client = accept4(listener_, nullptr, nullptr, SOCK_CLOEXEC);
    if (client < 0) continue;
    std::lock_guard lock(mutex_);
    connections_.emplace_back([this, client] { relay(client); });
  }
}

// Runs on the connection's own thread, which enters the station's namespace
// for good (the listener stays in the launcher's).
int DashboardRelay::connect_to_station() {
  std::ifstream in(station_address_file_);
  std::string url;
  if (!(in >> url)) return -1;  // not serving yet: the browser retries
  const std::uint16_t port = port_of_url(url);
  const int ns = open(station_netns_.c_str(), O_RDONLY | O_CLOEXEC);
  if (port == 0 || ns < 0) {
    if (ns >= 0) close(ns);
    return -1;
  }
  // Already there (the namespace is the launcher's own): no privilege needed.
  struct stat target {};
  struct stat own {};
  const bool same = fstat(ns, &target) == 0 && stat("/proc/thread-self/ns/net", &own) == 0 &&
                    target.st_dev == own.st_dev && target.st_ino == own.st_ino;
  const int entered = same ? 0 : setns(ns, CLONE_NEWNET);
  close(ns);
  if (entered != 0) return -1;
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  const sockaddr_in a = ipv4("127.0.0.1", port);
  if (fd >= 0 && connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0) return fd;
  if (fd >= 0) close(fd);
  return -1;
}

void DashboardRelay::relay(int client) {
  const int station = connect_to_station();
  while (station >= 0 && !stop_) {
    pollfd p[2] = {{client, POLLIN, 0}, {station, POLLIN, 0}};
    if (poll(p, 2, kPollMs) <= 0) continue;
    if ((p[0].revents & (POLLIN | POLLHUP | POLLERR)) != 0 && !pump(client, station)) break;
    if ((p[1].revents & (POLLIN | POLLHUP | POLLERR)) != 0 && !pump(station, client)) break;
  }
  if (station >= 0) close(station);
  close(client);
}

}  // namespace covernet::cli
