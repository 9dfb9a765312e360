#include "netns/netns_topology.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <ifaddrs.h>
#include <netinet/in.h>
#include <sched.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "launch/system_tool.hpp"

namespace covernet::cli {

namespace {

namespace fs = std::filesystem;
constexpr const char* kNetnsDir = "/run/netns";

// Effective capability bit `cap` of this process, from /proc/self/status.
bool has_capability(int cap) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("CapEff:", 0) != 0) continue;
    const unsigned long long bits = std::stoull(line.substr(7), nullptr, 16);
    return (bits >> cap & 1ULL) != 0;
  }
  return false;
}

std::string address_in_use(const Ipv4Subnet& subnet) {
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return "";
  std::string found;
  for (ifaddrs* i = list; i != nullptr && found.empty(); i = i->ifa_next) {
    if (i->ifa_addr == nullptr || i->ifa_addr->sa_family != AF_INET) continue;
    const auto* in = reinterpret_cast<const sockaddr_in*>(i->ifa_addr);
    const std::uint32_t a = ntohl(in->sin_addr.s_addr);
    if (subnet.contains(a)) found = format_ipv4(a) + " on " + i->ifa_name;
  }
  freeifaddrs(list);
  return found;
}

bool launcher_alive(int pid) {
  if (pid <= 0 || (kill(pid, 0) != 0 && errno == ESRCH)) return false;
  std::ifstream comm("/proc/" + std::to_string(pid) + "/comm");
  std::string name;
  std::getline(comm, name);
  return name == "covernet";
}

}  // namespace

std::string netns_unavailable_reason(const std::string& subnet) {
  constexpr int kCapNetAdmin = 12;
  constexpr int kCapSysAdmin = 21;
  if (!has_capability(kCapNetAdmin) || !has_capability(kCapSysAdmin)) {
    return "--netns needs root (CAP_NET_ADMIN and CAP_SYS_ADMIN) to create network namespaces; "
           "run it with sudo, or drop --netns (then only the emulated link model applies)";
  }
  if (find_tool("ip").empty()) return "--netns needs the 'ip' tool (Debian package iproute2)";
  if (find_tool("nft").empty()) return "--netns needs the 'nft' tool (Debian package nftables)";
  Ipv4Subnet net;
  try {
    net = parse_subnet(subnet);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  if (const std::string used = address_in_use(net); !used.empty()) {
    return "the --netns subnet " + subnet + " is already in use here (" + used + ")";
  }
  return "";
}

std::size_t remove_netns_leftovers() {
  std::error_code ec;
  std::size_t removed = 0;
  std::vector<std::string> stale;
  for (const auto& entry : fs::directory_iterator(kNetnsDir, ec)) {
    const std::string name = entry.path().filename().string();
    const auto id = netns_run_id(name);
    if (id && *id != getpid() && !launcher_alive(*id)) stale.push_back(name);
  }
  for (const std::string& name : stale) {
    if (run_tool({"ip", "netns", "del", name}).ok()) ++removed;
  }
  return removed;
}

NetnsTopology::NetnsTopology(NetnsPlan plan) : plan_(std::move(plan)) {
  try {
    run({"ip", "netns", "add", plan_.switch_netns});
    created_.push_back(plan_.switch_netns);
    const std::vector<std::string> sw{"ip", "-n", plan_.switch_netns};
    auto in_switch = [&](std::vector<std::string> args) {
      std::vector<std::string> argv = sw;
      argv.insert(argv.end(), args.begin(), args.end());
      run(argv);
    };
    in_switch({"link", "add", plan_.bridge, "type", "bridge"});
    in_switch({"link", "set", plan_.bridge, "up"});
    for (const NetnsHost& h : plan_.hosts) {
      run({"ip", "netns", "add", h.netns});
      created_.push_back(h.netns);
      in_switch(
          {"link", "add", h.veth, "type", "veth", "peer", "name", plan_.host_interface, "netns", h.netns});
      in_switch({"link", "set", h.veth, "master", plan_.bridge, "up"});
      run({"ip", "-n", h.netns, "addr", "add", plan_.cidr(h), "dev", plan_.host_interface});
      run({"ip", "-n", h.netns, "link", "set", plan_.host_interface, "up"});
      run({"ip", "-n", h.netns, "link", "set", "lo", "up"});
    }
  } catch (...) {
    teardown();
    throw;
  }
}

NetnsTopology::~NetnsTopology() { teardown(); }

void NetnsTopology::run(const std::vector<std::string>& argv, const std::string& input) {
  const ToolResult r = run_tool(argv, input);
  if (r.ok()) return;
  std::string cmd;
  for (const std::string& a : argv) cmd += (cmd.empty() ? "" : " ") + a;
  std::string out = r.output;
  while (!out.empty() && out.back() == '\n') out.pop_back();
  throw NetnsError("'" + cmd + "' failed" + (out.empty() ? "" : ": " + out));
}

void NetnsTopology::enter(const std::string& host) {
  const std::string path = std::string(kNetnsDir) + "/" + plan_.host(host).netns;
  const int target = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (target < 0) throw NetnsError("cannot open " + path + ": " + std::strerror(errno));
  if (original_netns_fd_ < 0) original_netns_fd_ = open("/proc/thread-self/ns/net", O_RDONLY | O_CLOEXEC);
  const int rc = setns(target, CLONE_NEWNET);
  const int err = errno;
  close(target);
  if (rc != 0) throw NetnsError("cannot enter network namespace " + path + ": " + std::strerror(err));
}

std::vector<std::string> NetnsTopology::exec_prefix(const std::string& host) const {
  return {find_tool("ip"), "netns", "exec", plan_.host(host).netns};
}

void NetnsTopology::load_rules(const std::string& host, const std::string& script) {
  run({"ip", "netns", "exec", plan_.host(host).netns, "nft", "-f", "-"}, script);
}

std::string NetnsTopology::list_rules(const std::string& host) {
  const ToolResult r =
      run_tool({"ip", "netns", "exec", plan_.host(host).netns, "nft", "list", "table", "inet", "covernet"});
  return r.ok() ? r.output : "";
}

void NetnsTopology::teardown() {
  if (original_netns_fd_ >= 0) {
    setns(original_netns_fd_, CLONE_NEWNET);
    close(original_netns_fd_);
    original_netns_fd_ = -1;
  }
  // Deleting a namespace deletes its interfaces, and a veth takes its peer
  // with it; the host namespaces go first, the bridge's last.
  for (auto it = created_.rbegin(); it != created_.rend(); ++it) run_tool({"ip", "netns", "del", *it});
  created_.clear();
}

}  // namespace covernet::cli
