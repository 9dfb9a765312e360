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

// What a deployment's governance protects beyond authentication and access
// control (which every profile keeps): `encrypt` (the default) encrypts
// RTPS messages, discovery, liveliness and every topic's metadata and data;
// `payload` encrypts discovery, liveliness and the data of every sample but
// leaves RTPS messages and submessage metadata (heartbeats, acknacks, gaps)
// unprotected, which a rogue on the wire can then forge. (SIGN everywhere
// was tried: Fast DDS 2.9 fails to decode the signed payloads of a mission.)
enum class ProtectionProfile { encrypt, payload };

// The profile named `name` ("encrypt", "payload"); throws
// SecurityError naming the value and the choices otherwise.
ProtectionProfile protection_profile_named(const std::string& name);
std::string to_string(ProtectionProfile profile);

// Only authenticated participants join; reading and writing a topic needs a
// permissions grant; what is encrypted or signed is `profile`'s.
Governance covernet_governance(const DomainRange& domains,
                               ProtectionProfile profile = ProtectionProfile::encrypt);

std::string governance_xml(const Governance& governance);

}  // namespace covernet::security
