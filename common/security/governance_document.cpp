#include "security/governance_document.hpp"

#include <sstream>

#include "core/io/xml_escape.hpp"
#include "security/security_error.hpp"
#include "security/xml_text.hpp"

namespace covernet::security {

ProtectionProfile protection_profile_named(const std::string& name) {
  for (ProtectionProfile p : {ProtectionProfile::encrypt, ProtectionProfile::payload}) {
    if (to_string(p) == name) return p;
  }
  throw SecurityError("protection profile '" + name + "' is not one of encrypt, payload");
}

std::string to_string(ProtectionProfile profile) {
  switch (profile) {
    case ProtectionProfile::encrypt:
      return "encrypt";
    case ProtectionProfile::payload:
      return "payload";
  }
  return "encrypt";
}

Governance covernet_governance(const DomainRange& domains, ProtectionProfile profile) {
  const ProtectionKind all = ProtectionKind::encrypt;
  const ProtectionKind messages = profile == ProtectionProfile::payload ? ProtectionKind::none : all;
  Governance g;
  g.domains = domains;
  g.allow_unauthenticated_participants = false;
  g.enable_join_access_control = true;
  g.discovery_protection_kind = all;
  g.liveliness_protection_kind = all;
  g.rtps_protection_kind = messages;
  g.covernet_topics.topic_expression = "covernet/*";
  g.covernet_topics.enable_discovery_protection = true;
  g.covernet_topics.enable_liveliness_protection = true;
  g.covernet_topics.enable_read_access_control = true;
  g.covernet_topics.enable_write_access_control = true;
  g.covernet_topics.metadata_protection_kind = messages;
  g.covernet_topics.data_protection_kind = all;
  return g;
}

namespace {
const char* kind_name(ProtectionKind kind) {
  switch (kind) {
    case ProtectionKind::none:
      return "NONE";
    case ProtectionKind::sign:
      return "SIGN";
    case ProtectionKind::encrypt:
      return "ENCRYPT";
  }
  return "NONE";
}
const char* flag(bool b) { return b ? "true" : "false"; }

void write_topic_rule(std::ostream& x, const TopicRule& r) {
  x << "        <topic_rule>\n"
    << "          <topic_expression>" << core::xml_escape(r.topic_expression) << "</topic_expression>\n"
    << "          <enable_discovery_protection>" << flag(r.enable_discovery_protection)
    << "</enable_discovery_protection>\n"
    << "          <enable_liveliness_protection>" << flag(r.enable_liveliness_protection)
    << "</enable_liveliness_protection>\n"
    << "          <enable_read_access_control>" << flag(r.enable_read_access_control)
    << "</enable_read_access_control>\n"
    << "          <enable_write_access_control>" << flag(r.enable_write_access_control)
    << "</enable_write_access_control>\n"
    << "          <metadata_protection_kind>" << kind_name(r.metadata_protection_kind)
    << "</metadata_protection_kind>\n"
    << "          <data_protection_kind>" << kind_name(r.data_protection_kind) << "</data_protection_kind>\n"
    << "        </topic_rule>\n";
}
}  // namespace

// Element order is the schema's: Fast DDS 2.9's parser expects each in its place.
std::string governance_xml(const Governance& g) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
    << "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\""
    << " xsi:noNamespaceSchemaLocation=\"omg_shared_ca_governance.xsd\">\n"
    << "  <domain_access_rules>\n"
    << "    <domain_rule>\n"
    << domains_xml(g.domains, "      ") << "      <allow_unauthenticated_participants>"
    << flag(g.allow_unauthenticated_participants) << "</allow_unauthenticated_participants>\n"
    << "      <enable_join_access_control>" << flag(g.enable_join_access_control)
    << "</enable_join_access_control>\n"
    << "      <discovery_protection_kind>" << kind_name(g.discovery_protection_kind)
    << "</discovery_protection_kind>\n"
    << "      <liveliness_protection_kind>" << kind_name(g.liveliness_protection_kind)
    << "</liveliness_protection_kind>\n"
    << "      <rtps_protection_kind>" << kind_name(g.rtps_protection_kind) << "</rtps_protection_kind>\n"
    << "      <topic_access_rules>\n";
  write_topic_rule(x, g.covernet_topics);
  x << "      </topic_access_rules>\n"
    << "    </domain_rule>\n"
    << "  </domain_access_rules>\n"
    << "</dds>\n";
  return x.str();
}

}  // namespace covernet::security
