#include "security/permissions_document.hpp"

#include <iomanip>
#include <sstream>

#include "core/io/xml_escape.hpp"
#include "security/security_error.hpp"
#include "security/xml_text.hpp"

namespace covernet::security {

Validity grant_validity_for(const Validity& certificate) {
  return {certificate.not_before - 86400, certificate.not_after};
}

namespace {
// "%Y-%m-%dT%H:%M:%S" without a zone: the form Fast DDS 2.9 parses.
std::string grant_time(std::time_t t) {
  std::string text = utc_timestamp(t);
  text.pop_back();  // the 'Z'
  return text;
}

void write_topics(std::ostream& x, const char* element, const std::vector<std::string>& topics) {
  if (topics.empty()) return;
  x << "        <" << element << ">\n          <topics>\n";
  for (const std::string& t : topics) x << "            <topic>" << core::xml_escape(t) << "</topic>\n";
  x << "          </topics>\n        </" << element << ">\n";
}
}  // namespace

std::string permissions_xml(const PermissionsGrant& g) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
    << "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\""
    << " xsi:noNamespaceSchemaLocation=\"omg_shared_ca_permissions.xsd\">\n"
    << "  <permissions>\n"
    << "    <grant name=\"" << core::xml_escape(g.process_id) << "\">\n"
    << "      <subject_name>" << core::xml_escape(g.subject) << "</subject_name>\n"
    << "      <validity>\n"
    << "        <not_before>" << grant_time(g.validity.not_before) << "</not_before>\n"
    << "        <not_after>" << grant_time(g.validity.not_after) << "</not_after>\n"
    << "      </validity>\n"
    << "      <allow_rule>\n"
    << domains_xml(g.domains, "        ");
  write_topics(x, "publish", g.topics.publish);
  write_topics(x, "subscribe", g.topics.subscribe);
  x << "      </allow_rule>\n"
    << "      <default>DENY</default>\n"
    << "    </grant>\n"
    << "  </permissions>\n"
    << "</dds>\n";
  return x.str();
}

namespace {
std::string required_element(std::string_view xml, std::string_view tag) {
  std::optional<std::string> text = element_text(xml, tag);
  if (!text) throw SecurityError("it has no <" + std::string(tag) + ">");
  return *text;
}

// As Fast DDS 2.9's PermissionsParser: std::get_time "%Y-%m-%dT%T", then mktime.
std::time_t local_grant_time(const std::string& text, std::string_view tag) {
  std::tm tm{};
  std::istringstream in(text);
  in >> std::get_time(&tm, "%Y-%m-%dT%T");
  if (in.fail()) throw SecurityError("its <" + std::string(tag) + "> '" + text + "' is no date and time");
  return std::mktime(&tm);
}
}  // namespace

GrantTerms read_grant_terms(std::string_view xml) {
  GrantTerms terms;
  terms.subject = required_element(xml, "subject_name");
  terms.validity.not_before = local_grant_time(required_element(xml, "not_before"), "not_before");
  terms.validity.not_after = local_grant_time(required_element(xml, "not_after"), "not_after");
  return terms;
}

}  // namespace covernet::security
