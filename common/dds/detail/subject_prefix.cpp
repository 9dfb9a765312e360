#include "dds/detail/subject_prefix.hpp"

#include <openssl/evp.h>
#include <openssl/obj_mac.h>
#include <openssl/pem.h>
#include <openssl/x509.h>

#include <algorithm>
#include <cstdio>
#include <memory>

#include "dds/error.hpp"

namespace covernet::dds::detail {

namespace {

struct NameFree {
  void operator()(X509_NAME* n) const { X509_NAME_free(n); }
};
using NamePtr = std::unique_ptr<X509_NAME, NameFree>;

NamePtr read_subject(const std::filesystem::path& certificate) {
  std::FILE* file = std::fopen(certificate.c_str(), "r");
  if (file == nullptr) throw DdsError("cannot read certificate " + certificate.string());
  X509* cert = PEM_read_X509(file, nullptr, nullptr, nullptr);
  std::fclose(file);
  if (cert == nullptr) throw DdsError(certificate.string() + " is no PEM certificate");
  NamePtr subject(X509_NAME_dup(X509_get_subject_name(cert)));
  X509_free(cert);
  if (!subject) throw DdsError("cannot copy the subject of " + certificate.string());
  return subject;
}

// adjust_participant_key: 0x80, then bits 0..46 of SHA-256(DER subject).
AuthenticatedPrefix prefix_of_name(const X509_NAME* name) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (X509_NAME_digest(name, EVP_sha256(), md, &length) != 1 || length != 32) {
    throw DdsError("SHA-256 of a certificate subject failed");
  }
  AuthenticatedPrefix p{};
  p[0] = static_cast<std::uint8_t>(0x80 | (md[0] >> 1));
  for (std::size_t i = 1; i < p.size(); ++i) {
    p[i] = static_cast<std::uint8_t>((md[i - 1] << 7) | (md[i] >> 1));
  }
  return p;
}

}  // namespace

// The subject with its CN's value replaced, every other attribute, its
// order, set grouping and string type kept, so the DER matches what
// `covernet security init` wrote into that process's certificate.
struct SubjectPrefixes::Template {
  NamePtr subject;
  int cn_index = -1;

  NamePtr with_cn(const std::string& value) const {
    NamePtr out(X509_NAME_new());
    for (int i = 0; i < X509_NAME_entry_count(subject.get()); ++i) {
      const X509_NAME_ENTRY* e = X509_NAME_get_entry(subject.get(), i);
      const ASN1_STRING* data = X509_NAME_ENTRY_get_data(e);
      const bool cn = i == cn_index;
      const auto* bytes =
          cn ? reinterpret_cast<const unsigned char*>(value.data()) : ASN1_STRING_get0_data(data);
      const int len = cn ? static_cast<int>(value.size()) : ASN1_STRING_length(data);
      const int set =
          i == 0 ? 0
                 : (X509_NAME_ENTRY_set(e) == X509_NAME_ENTRY_set(X509_NAME_get_entry(subject.get(), i - 1))
                        ? -1
                        : 0);
      if (X509_NAME_add_entry_by_OBJ(out.get(), X509_NAME_ENTRY_get_object(e), ASN1_STRING_type(data), bytes,
                                     len, -1, set) != 1) {
        throw DdsError("cannot build the certificate subject of '" + value + "'");
      }
    }
    return out;
  }
};

SubjectPrefixes::SubjectPrefixes(const std::filesystem::path& own_certificate)
    : template_(std::make_unique<Template>()) {
  template_->subject = read_subject(own_certificate);
  template_->cn_index = X509_NAME_get_index_by_NID(template_->subject.get(), NID_commonName, -1);
  if (template_->cn_index < 0) throw DdsError(own_certificate.string() + ": the subject has no CN");
  own_ = prefix_of_name(template_->subject.get());
}

SubjectPrefixes::~SubjectPrefixes() = default;

AuthenticatedPrefix SubjectPrefixes::of(const std::string& process_id) const {
  std::lock_guard lock(mutex_);
  if (const auto it = cache_.find(process_id); it != cache_.end()) return it->second;
  const AuthenticatedPrefix p = prefix_of_name(template_->with_cn(process_id).get());
  cache_.emplace(process_id, p);
  return p;
}

}  // namespace covernet::dds::detail
