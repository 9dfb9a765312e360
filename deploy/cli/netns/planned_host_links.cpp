#include "netns/planned_host_links.hpp"

#include <stdexcept>
#include <utility>

namespace covernet::cli {

namespace {

bool same_outages(const core::LinkSpec& a, const core::LinkSpec& b) {
  if (a.outages.size() != b.outages.size()) return false;
  for (std::size_t i = 0; i < a.outages.size(); ++i) {
    if (a.outages[i].start != b.outages[i].start || a.outages[i].end != b.outages[i].end) return false;
  }
  return true;
}

bool same_impairment(const core::LinkSpec& a, const core::LinkSpec& b) {
  return a.packet_loss == b.packet_loss && a.bandwidth == b.bandwidth && same_outages(a, b);
}

std::string named(const HostLink& l) { return l.link + " (" + l.a + " - " + l.b + ")"; }

}  // namespace

bool has_real_impairment(const core::LinkSpec& spec) {
  return spec.packet_loss > 0.0 || spec.bandwidth > 0.0 || !spec.outages.empty();
}

std::vector<HostLink> links_between_hosts(const std::vector<HostLink>& links,
                                          const std::map<std::string, std::string>& host_of) {
  std::vector<HostLink> out;
  std::map<std::pair<std::string, std::string>, std::size_t> index;  // host pair -> entry in out
  std::map<std::pair<std::string, std::string>, std::string> first;  // host pair -> the link that made it
  for (const HostLink& l : links) {
    const std::string& ha = host_of.at(l.a);
    const std::string& hb = host_of.at(l.b);
    if (ha == hb) {
      if (has_real_impairment(l.spec)) {
        throw std::invalid_argument(
            "link " + named(l) + " has packet_loss, bandwidth or outages, but both agents run on host " + ha +
            ": --netns imposes them only on packets between hosts; place the agents on different hosts "
            "or drop the link's real impairments");
      }
      continue;
    }
    const auto pair = ha < hb ? std::make_pair(ha, hb) : std::make_pair(hb, ha);
    if (const auto it = index.find(pair); it != index.end()) {
      if (!same_impairment(out[it->second].spec, l.spec)) {
        throw std::invalid_argument("links " + first[pair] + " and " + named(l) + " both run between hosts " +
                                    pair.first + " and " + pair.second +
                                    " but differ in packet_loss, bandwidth or outages: one host pair "
                                    "carries one rule; give them the same impairments or other hosts");
      }
      continue;
    }
    index[pair] = out.size();
    first[pair] = named(l);
    out.push_back(HostLink{l.link, pair.first, pair.second, l.spec});
  }
  return out;
}

}  // namespace covernet::cli
