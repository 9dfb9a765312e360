#pragma once
// How each link of an area mission is doing, measured from what the
// dashboard already watches: the bundle transfers and custody acks on the bus
// (duplicates a receiver got again, and how long a bundle stayed with the
// sender until the receiver took custody: p50/p95 over the last bundles), the
// sender's counters (bundles sent and retransmitted, held now and at peak),
// and, in a --netns run, the real packets sent and dropped on the link.
// Monitoring only; inputs may arrive in any order.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/dashboard/link_packets.hpp"
#include "core/step/agent.hpp"
#include "core/step/bundle.hpp"

namespace covernet::core {

// Each link's final figures, written by the ground station's dashboard for the run summary.
inline constexpr const char* kLinksFile = "dashboard/links.json";

struct LinkQuality {
  std::string link;  // the scenario key: sn_gn, gn_gateway, gateway_ground
  std::string a;     // the sender: bundles cross the link from a to b
  std::string b;
  std::uint64_t bundles_sent = 0;     // a's transmissions, first tries and retries
  std::uint64_t retransmissions = 0;  // a's
  std::uint64_t duplicates = 0;       // copies b received of a bundle it already had
  std::uint64_t held = 0;             // bundles a holds now
  std::uint64_t peak_held = 0;
  std::uint64_t custody_passed = 0;  // bundles b took custody of
  std::optional<double> delay_p50;   // sim seconds from a having a bundle to b's custody ack
  std::optional<double> delay_p95;
  std::optional<LinkPackets> packets;  // --netns only
  // dropped / sent of the real packets, if any were sent.
  std::optional<double> packet_loss() const;
  friend bool operator==(const LinkQuality&, const LinkQuality&) = default;
};

nlohmann::json to_json(const LinkQuality& q);

class LinkQualityTracker {
 public:
  // `links`: each link's key, sender and receiver (the other figures zero);
  // `window`: the bundles the delay percentiles cover.
  explicit LinkQualityTracker(std::vector<LinkQuality> links, std::size_t window = 64);

  void on_transfer(const std::string& from, const std::string& to, const Bundle& bundle);
  // `from` took custody of `ids` from `to` at sim time t.
  void on_ack(const std::string& from, const std::string& to, const std::vector<BundleId>& ids, double t);
  void on_counters(const std::string& agent, const AgentCounters& counters);
  void on_packets(const std::vector<LinkPackets>& packets);

  // Indices of the links whose figures changed since the last call.
  std::vector<std::size_t> take_changed();
  const std::vector<LinkQuality>& links() const { return links_; }

 private:
  struct Crossing {
    std::uint64_t transfers = 0;
    std::optional<double> acked;  // b's first custody ack
    bool measured = false;        // its delay is in the window
  };
  std::optional<std::size_t> link_of(const std::string& a, const std::string& b) const;
  void note_custody(const std::string& agent, const BundleId& id, double t);
  void try_measure(std::size_t link, const BundleId& id);
  void add_delay(std::size_t link, double delay);

  std::size_t window_;
  std::vector<LinkQuality> links_;
  std::map<std::pair<std::string, std::string>, std::size_t> index_;
  std::map<std::string, std::vector<std::size_t>> outgoing_;
  std::vector<std::map<BundleId, Crossing>> crossings_;
  std::map<std::pair<std::string, BundleId>, double> custody_since_;  // (agent, bundle) -> when it had it
  std::vector<std::deque<double>> delays_;
  std::vector<bool> changed_;
};

}  // namespace covernet::core
