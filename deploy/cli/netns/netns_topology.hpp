#pragma once
// The live network of `covernet run --netns`: creates the namespaces, bridge,
// veths and addresses of a NetnsPlan, loads each host's nftables rules, and
// removes all of it when destroyed (also when construction fails half-way).
// What a crashed launcher left behind is found by the run-specific prefix and
// removed by the next run (remove_netns_leftovers).

#include <stdexcept>
#include <string>
#include <vector>

#include "netns/netns_plan.hpp"

namespace covernet::cli {

struct NetnsError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Why --netns cannot work here (not root / no CAP_NET_ADMIN and
// CAP_SYS_ADMIN, ip or nft missing, the subnet already in use), or "" if it can.
std::string netns_unavailable_reason(const std::string& subnet = kNetnsSubnet);

// Deletes namespaces named by plan_netns whose launcher is no longer running.
// Returns how many were deleted.
std::size_t remove_netns_leftovers();

class NetnsTopology {
 public:
  // Throws NetnsError naming the command that failed; nothing is left behind then.
  explicit NetnsTopology(NetnsPlan plan);
  ~NetnsTopology();
  NetnsTopology(const NetnsTopology&) = delete;
  NetnsTopology& operator=(const NetnsTopology&) = delete;

  const NetnsPlan& plan() const { return plan_; }
  // Moves the calling thread into `host`'s namespace; sockets it opens from
  // now on (e.g. a DDS participant's) live there. Undone by the destructor.
  void enter(const std::string& host);
  // The command prefix that runs a program inside `host`'s namespace.
  std::vector<std::string> exec_prefix(const std::string& host) const;
  // Replaces `host`'s nftables ruleset by `script` (an `nft -f` script).
  void load_rules(const std::string& host, const std::string& script);
  // `nft list table inet covernet` in `host`'s namespace ("" if it has none).
  std::string list_rules(const std::string& host);
  // Every namespace and interface of this run is gone (teardown is idempotent).
  void teardown();

 private:
  void run(const std::vector<std::string>& argv, const std::string& input = {});
  NetnsPlan plan_;
  std::vector<std::string> created_;  // namespaces, in creation order
  int original_netns_fd_ = -1;
};

}  // namespace covernet::cli
