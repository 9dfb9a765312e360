#include "core/mission/link_spec_reader.hpp"

namespace covernet::core {

LinkSpec read_link_spec(YamlReader links, const std::string& key, bool has_range) {
  LinkSpec spec;
  auto node = links.optional_child(key);
  if (!node) return spec;
  if (has_range) spec.range = node->optional<double>("range", spec.range, ValueRange::positive());
  spec.loss = node->optional<double>("loss", 0.0, ValueRange::closed(0.0, 1.0));
  spec.packet_loss = node->optional<double>("packet_loss", 0.0, ValueRange::closed(0.0, 0.9));
  spec.bandwidth = node->optional<double>("bandwidth", 0.0, ValueRange::at_least(1000.0));
  for (YamlReader o : node->optional_list("outages")) {
    Outage outage;
    outage.start = o.require<double>("start", ValueRange::non_negative());
    outage.end = o.require<double>("end", ValueRange::non_negative());
    if (outage.end <= outage.start) o.fail("end must be greater than start");
    spec.outages.push_back(outage);
  }
  return spec;
}

}  // namespace covernet::core
