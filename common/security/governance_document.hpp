#pragma once
// The governance document (DDS Security's domain governance, as Fast DDS 2.9
// parses it): what the domains of a deployment protect. Every protection
// kind covernet uses is set in covernet_governance(), the one place to relax one.

#include <string>

#include "security/domain_range.hpp"

namespace covernet::security {

enum class ProtectionKind { none, sign, encrypt };

struct TopicRule {
  std::string topic_expression;  // fnmatch pattern, e.g. "covernet/*"
  bool enable_discovery_protection = true;
  bool enable_liveliness_protection = true;
  bool enable_read_access_control = true;
  bool enable_write_access_control = true;
  ProtectionKind metadata_protection_kind = ProtectionKind::encrypt;
  ProtectionKind data_protection_kind = ProtectionKind::encrypt;
};

struct Governance {
  DomainRange domains;
  bool allow_unauthenticated_participants = false;
  bool enable_join_access_control = true;
  ProtectionKind discovery_protection_kind = ProtectionKind::encrypt;
  ProtectionKind liveliness_protection_kind = ProtectionKind::encrypt;
  ProtectionKind rtps_protection_kind = ProtectionKind::encrypt;
  TopicRule covernet_topics;  // the rule for every covernet topic
};

// Only authenticated participants join; discovery, liveliness, RTPS messages
// and every covernet topic's metadata and data are encrypted; reading and
// writing a topic needs a permissions grant.
Governance covernet_governance(const DomainRange& domains);

std::string governance_xml(const Governance& governance);

}  // namespace covernet::security
