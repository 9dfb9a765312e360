#pragma once
// A scenario's `links.<key>` block (loss, packet_loss, bandwidth, outages,
// and range where the link has one), shared by every mission kind.

#include <string>

#include "core/dtn/contact_model.hpp"
#include "core/scenario/yaml_reader.hpp"

namespace covernet::core {

// Defaults (an ideal link) if `links` has no `key`.
LinkSpec read_link_spec(YamlReader links, const std::string& key, bool has_range);

}  // namespace covernet::core
