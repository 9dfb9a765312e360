#include "core/dashboard/link_quality_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace covernet::core {

namespace {

nlohmann::json number_or_null(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json();
}

// Nearest-rank percentile of a non-empty sorted list.
double percentile(const std::vector<double>& sorted, double p) {
  const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

}  // namespace

std::optional<double> LinkQuality::packet_loss() const {
  if (!packets || packets->sent == 0) return std::nullopt;
  return static_cast<double>(packets->dropped) / static_cast<double>(packets->sent);
}

nlohmann::json to_json(const LinkQuality& q) {
  return {{"link", q.link},
          {"a", q.a},
          {"b", q.b},
          {"bundles_sent", q.bundles_sent},
          {"retransmissions", q.retransmissions},
          {"duplicates", q.duplicates},
          {"held", q.held},
          {"peak_held", q.peak_held},
          {"custody_passed", q.custody_passed},
          {"delay_p50", number_or_null(q.delay_p50)},
          {"delay_p95", number_or_null(q.delay_p95)},
          {"packets_sent", q.packets ? nlohmann::json(q.packets->sent) : nlohmann::json()},
          {"packets_dropped", q.packets ? nlohmann::json(q.packets->dropped) : nlohmann::json()},
          {"packet_loss", number_or_null(q.packet_loss())}};
}

LinkQualityTracker::LinkQualityTracker(std::vector<LinkQuality> links, std::size_t window)
    : window_(std::max<std::size_t>(window, 1)),
      links_(std::move(links)),
      crossings_(links_.size()),
      delays_(links_.size()),
      changed_(links_.size(), false) {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    index_[{links_[i].a, links_[i].b}] = i;
    outgoing_[links_[i].a].push_back(i);
  }
}

std::optional<std::size_t> LinkQualityTracker::link_of(const std::string& a, const std::string& b) const {
  const auto it = index_.find({a, b});
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

void LinkQualityTracker::on_transfer(const std::string& from, const std::string& to, const Bundle& bundle) {
  const auto link = link_of(from, to);
  if (!link) return;
  Crossing& c = crossings_[*link][bundle.id];
  if (++c.transfers > 1) {
    ++links_[*link].duplicates;
    changed_[*link] = true;
  }
  // The origin has had the bundle since it made it.
  if (from == bundle.id.origin) note_custody(from, bundle.id, bundle.created);
}

void LinkQualityTracker::on_ack(const std::string& from, const std::string& to,
                                const std::vector<BundleId>& ids, double t) {
  const auto link = link_of(to, from);
  if (!link) return;
  for (const BundleId& id : ids) {
    Crossing& c = crossings_[*link][id];
    if (c.acked && *c.acked <= t) continue;
    if (!c.acked) {
      ++links_[*link].custody_passed;
      changed_[*link] = true;
    }
    c.acked = t;
    try_measure(*link, id);
    note_custody(from, id, t);
  }
}

void LinkQualityTracker::note_custody(const std::string& agent, const BundleId& id, double t) {
  auto [it, fresh] = custody_since_.try_emplace({agent, id}, t);
  if (!fresh && it->second <= t) return;
  it->second = t;
  const auto out = outgoing_.find(agent);
  if (out == outgoing_.end()) return;
  for (std::size_t link : out->second) try_measure(link, id);
}

void LinkQualityTracker::try_measure(std::size_t link, const BundleId& id) {
  const auto c = crossings_[link].find(id);
  if (c == crossings_[link].end() || c->second.measured || !c->second.acked) return;
  const auto since = custody_since_.find({links_[link].a, id});
  if (since == custody_since_.end()) return;
  c->second.measured = true;
  add_delay(link, std::max(0.0, *c->second.acked - since->second));
}

void LinkQualityTracker::add_delay(std::size_t link, double delay) {
  std::deque<double>& d = delays_[link];
  d.push_back(delay);
  if (d.size() > window_) d.pop_front();
  std::vector<double> sorted(d.begin(), d.end());
  std::sort(sorted.begin(), sorted.end());
  links_[link].delay_p50 = percentile(sorted, 0.50);
  links_[link].delay_p95 = percentile(sorted, 0.95);
  changed_[link] = true;
}

void LinkQualityTracker::on_counters(const std::string& agent, const AgentCounters& c) {
  const auto out = outgoing_.find(agent);
  if (out == outgoing_.end()) return;
  for (std::size_t i : out->second) {
    LinkQuality& q = links_[i];
    if (q.bundles_sent == c.transmissions && q.retransmissions == c.retransmissions && q.held == c.held &&
        q.peak_held == c.peak_held) {
      continue;
    }
    q.bundles_sent = c.transmissions;
    q.retransmissions = c.retransmissions;
    q.held = c.held;
    q.peak_held = c.peak_held;
    changed_[i] = true;
  }
}

void LinkQualityTracker::on_packets(const std::vector<LinkPackets>& packets) {
  for (const LinkPackets& p : packets) {
    auto link = link_of(p.a, p.b);
    if (!link) link = link_of(p.b, p.a);
    if (!link || links_[*link].packets == p) continue;
    links_[*link].packets = p;
    changed_[*link] = true;
  }
}

std::vector<std::size_t> LinkQualityTracker::take_changed() {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < changed_.size(); ++i) {
    if (changed_[i]) out.push_back(i);
    changed_[i] = false;
  }
  return out;
}

}  // namespace covernet::core
