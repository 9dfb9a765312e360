#include "security/process_files.hpp"

#include <sys/stat.h>

#include <cstdio>
#include <ctime>

#include "security/certificate.hpp"
#include "security/certificate_chain.hpp"
#include "security/file_text.hpp"
#include "security/key_material_layout.hpp"
#include "security/permissions_document.hpp"
#include "security/private_key.hpp"
#include "security/smime_document.hpp"

namespace covernet::security {

namespace fs = std::filesystem;

namespace {
const char* kInitAgain = "run covernet security init again";

void require_private_mode(const fs::path& key) {
  struct stat st {};
  if (::stat(key.c_str(), &st) != 0) throw SecurityError(key.string() + " cannot be examined");
  if ((st.st_mode & (S_IRWXG | S_IRWXO)) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    throw SecurityError(key.string() + " is readable by group/others (mode " + mode + "); chmod 600 it");
  }
}

void require_valid_now(const fs::path& file, const Validity& v, std::time_t now) {
  if (now > v.not_after) {
    throw SecurityError(file.string() + " expired on " + utc_date(v.not_after) + " (now " + utc_date(now) +
                        "); " + kInitAgain);
  }
  if (now < v.not_before) {
    throw SecurityError(file.string() + " is not valid before " + utc_timestamp(v.not_before) + " (now " +
                        utc_timestamp(now) + "); check this host's clock, or " + kInitAgain);
  }
}

void require_signed_by(const fs::path& file, X509* certificate, const fs::path& ca_file, X509* ca) {
  const ChainVerdict verdict = verify_signed_by(certificate, ca);
  if (verdict.trusted) return;
  if (verdict.other_issuer) {
    throw SecurityError(file.string() + " is not signed by " + ca_file.string() +
                        " (a certificate from another CA?)");
  }
  throw SecurityError(file.string() + " does not verify against " + ca_file.string() + ": " + verdict.reason);
}

// The signed text of a governance or permissions document.
std::string verified_content(const fs::path& file, const fs::path& ca_file, X509* ca) {
  const VerifiedDocument d = verify_document(read_file_text(file), ca);
  switch (d.fault) {
    case DocumentFault::none:
      return d.content;
    case DocumentFault::not_smime:
      throw SecurityError(file.string() + " is not an S/MIME signed document; " + kInitAgain);
    case DocumentFault::other_signer:
      throw SecurityError(file.string() + " is not signed by the permissions CA " + ca_file.string() +
                          " (a document from another init?)");
    case DocumentFault::altered:
      throw SecurityError(file.string() +
                          " was changed after it was signed (its signature does not match); " + kInitAgain);
  }
  return {};
}

void require_grant_for(const fs::path& file, const std::string& content, const std::string& subject,
                       std::time_t now) {
  GrantTerms terms;
  try {
    terms = read_grant_terms(content);
  } catch (const SecurityError& e) {
    throw SecurityError(file.string() + " is no permissions document: " + e.what());
  }
  if (terms.subject != subject) {
    throw SecurityError(file.string() + " grants '" + terms.subject + "', not this process's '" + subject +
                        "' (copied from another process?)");
  }
  if (now > terms.validity.not_after || now < terms.validity.not_before) {
    throw SecurityError(file.string() + "'s grant is valid from " + utc_timestamp(terms.validity.not_before) +
                        " to " + utc_timestamp(terms.validity.not_after) +
                        " as Fast DDS reads it (in this host's local time), not now (" + utc_timestamp(now) +
                        "); " + kInitAgain);
  }
}

void check_identity(const ProcessFiles& f, std::time_t now) {
  require_private_mode(f.private_key);
  const CertificateHandle ca = read_certificate(f.identity_ca);
  require_valid_now(f.identity_ca, certificate_validity(ca.get()), now);
  const CertificateHandle certificate = read_certificate(f.identity_certificate);
  require_valid_now(f.identity_certificate, certificate_validity(certificate.get()), now);
  require_signed_by(f.identity_certificate, certificate.get(), f.identity_ca, ca.get());
  const KeyHandle key = read_private_key(f.private_key);
  if (X509_check_private_key(certificate.get(), key.get()) != 1) {
    throw SecurityError(f.private_key.string() + " is not the key of " + f.identity_certificate.string() +
                        " (copied from another process or another init?)");
  }
  if (const std::string subject = certificate_subject(certificate.get()); subject != f.subject) {
    throw SecurityError(f.identity_certificate.string() + " is the certificate of '" + subject +
                        "', not of '" + f.subject + "'");
  }
}

void check_documents(const ProcessFiles& f, std::time_t now) {
  const CertificateHandle ca = read_certificate(f.permissions_ca);
  require_valid_now(f.permissions_ca, certificate_validity(ca.get()), now);
  verified_content(f.governance, f.permissions_ca, ca.get());
  require_grant_for(f.permissions, verified_content(f.permissions, f.permissions_ca, ca.get()), f.subject,
                    now);
}
}  // namespace

ProcessFiles check_process_files(const fs::path& dir, std::string_view process_id) {
  try {
    const ProcessFiles files = layout::process_files(dir, process_id);
    for (const fs::path& f : {files.identity_ca, files.permissions_ca, files.governance,
                              files.identity_certificate, files.private_key, files.permissions}) {
      read_file_text(f);
    }
    const std::time_t now = std::time(nullptr);
    check_identity(files, now);
    check_documents(files, now);
    return files;
  } catch (const SecurityError& e) {
    throw SecurityError(std::string(process_id) + ": " + e.what());
  }
}

}  // namespace covernet::security
