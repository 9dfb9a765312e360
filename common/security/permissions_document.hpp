#pragma once
// One process's permissions document (DDS Security's permissions, as Fast DDS
// 2.9 parses it): one grant for its subject, allowing the topics of its role
// on the deployment's domains and denying everything else.

#include <string>
#include <string_view>
#include <vector>

#include "security/domain_range.hpp"
#include "security/validity.hpp"

namespace covernet::security {

// Topic names or fnmatch patterns ("covernet/envelope/*") a process may write and read.
struct TopicGrant {
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
};

struct PermissionsGrant {
  std::string process_id;  // names the grant
  std::string subject;     // subject_for(process_id)
  Validity validity;
  DomainRange domains;
  TopicGrant topics;
};

// Fast DDS 2.9 reads a grant's times as the local time of the host it runs
// on. Starting the grant a day before its certificate means that no time zone
// makes it start later than the certificate; the certificate's own notBefore
// still bounds when the process can join.
Validity grant_validity_for(const Validity& certificate);

std::string permissions_xml(const PermissionsGrant& grant);

// The subject and validity of a document's grant, its times read as Fast DDS
// 2.9 reads them (local time). Throws SecurityError saying what is missing.
struct GrantTerms {
  std::string subject;
  Validity validity;
};
GrantTerms read_grant_terms(std::string_view xml);

}  // namespace covernet::security
