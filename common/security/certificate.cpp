#include "security/certificate.hpp"

#include <openssl/bn.h>
#include <openssl/pem.h>

#include "security/file_text.hpp"
#include "security/memory_bio.hpp"
#include "security/openssl_error.hpp"
#include "security/security_error.hpp"

namespace covernet::security {

namespace {
// RFC 2253 prints the last entry first: O then CN reads "CN=<name>,O=covernet".
void set_subject(X509* certificate, const std::string& common_name) {
  X509_NAME* name = X509_get_subject_name(certificate);
  const auto text = [](const std::string& s) { return reinterpret_cast<const unsigned char*>(s.c_str()); };
  if (X509_NAME_add_entry_by_txt(name, "O", MBSTRING_ASC, text("covernet"), -1, -1, 0) != 1 ||
      X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_ASC, text(common_name), -1, -1, 0) != 1) {
    throw_openssl_error("cannot name the certificate of " + common_name);
  }
}

// A random positive 63-bit serial: certificates of two inits never share one.
void set_random_serial(X509* certificate) {
  std::unique_ptr<BIGNUM, OpensslFree<BN_free>> serial(BN_new());
  if (!serial || BN_rand(serial.get(), 63, BN_RAND_TOP_ANY, BN_RAND_BOTTOM_ANY) != 1 ||
      BN_to_ASN1_INTEGER(serial.get(), X509_get_serialNumber(certificate)) == nullptr) {
    throw_openssl_error("cannot make a serial number");
  }
}

void set_validity(X509* certificate, const Validity& v) {
  if (ASN1_TIME_set(X509_getm_notBefore(certificate), v.not_before) == nullptr ||
      ASN1_TIME_set(X509_getm_notAfter(certificate), v.not_after) == nullptr) {
    throw_openssl_error("cannot set the validity of a certificate");
  }
}

const char* key_usage(CertificateRole role) {
  switch (role) {
    case CertificateRole::identity_ca:
      return "critical,keyCertSign,cRLSign";
    // `openssl smime -verify` and Fast DDS check the signer for S/MIME signing.
    case CertificateRole::permissions_ca:
      return "critical,digitalSignature,keyCertSign,cRLSign";
    case CertificateRole::participant:
      return "critical,digitalSignature";
  }
  return "";
}

void add_extension(X509* certificate, X509V3_CTX& context, int nid, const char* value) {
  ExtensionHandle extension(X509V3_EXT_conf_nid(nullptr, &context, nid, value));
  if (!extension || X509_add_ext(certificate, extension.get(), -1) != 1) {
    throw_openssl_error(std::string("cannot add the certificate extension ") + OBJ_nid2sn(nid) + "=" + value);
  }
}

void add_extensions(X509* certificate, X509* issuer, CertificateRole role) {
  X509V3_CTX context;
  X509V3_set_ctx_nodb(&context);
  X509V3_set_ctx(&context, issuer != nullptr ? issuer : certificate, certificate, nullptr, nullptr, 0);
  const bool ca = role != CertificateRole::participant;
  add_extension(certificate, context, NID_basic_constraints, ca ? "critical,CA:TRUE" : "critical,CA:FALSE");
  add_extension(certificate, context, NID_key_usage, key_usage(role));
  add_extension(certificate, context, NID_subject_key_identifier, "hash");
  add_extension(certificate, context, NID_authority_key_identifier, "keyid");
}
}  // namespace

CertificateHandle issue_certificate(const CertificateRequest& request, EVP_PKEY* subject_key, X509* issuer,
                                    EVP_PKEY* issuer_key) {
  CertificateHandle certificate(X509_new());
  if (!certificate || X509_set_version(certificate.get(), 2) != 1) {
    throw_openssl_error("cannot make a certificate");
  }
  set_random_serial(certificate.get());
  set_subject(certificate.get(), request.common_name);
  X509_NAME* issuer_name =
      issuer != nullptr ? X509_get_subject_name(issuer) : X509_get_subject_name(certificate.get());
  if (X509_set_issuer_name(certificate.get(), issuer_name) != 1 ||
      X509_set_pubkey(certificate.get(), subject_key) != 1) {
    throw_openssl_error("cannot make the certificate of " + request.common_name);
  }
  set_validity(certificate.get(), request.validity);
  add_extensions(certificate.get(), issuer, request.role);
  if (X509_sign(certificate.get(), issuer_key, EVP_sha256()) <= 0) {
    throw_openssl_error("cannot sign the certificate of " + request.common_name);
  }
  return certificate;
}

std::string certificate_pem(X509* certificate) {
  BioHandle out = bio_for_writing();
  if (PEM_write_bio_X509(out.get(), certificate) != 1) throw_openssl_error("cannot write a certificate");
  return bio_text(out.get());
}

CertificateHandle read_certificate(const std::filesystem::path& file) {
  BioHandle in = bio_reading(read_file_text(file));
  CertificateHandle certificate(PEM_read_bio_X509(in.get(), nullptr, nullptr, nullptr));
  if (!certificate) {
    take_openssl_errors();
    throw SecurityError(file.string() + " holds no certificate in PEM");
  }
  return certificate;
}

namespace {
std::time_t epoch_of(const ASN1_TIME* t) {
  std::tm tm{};
  if (t == nullptr || ASN1_TIME_to_tm(t, &tm) != 1)
    throw_openssl_error("cannot read a certificate's validity");
  return timegm(&tm);
}
}  // namespace

Validity certificate_validity(const X509* certificate) {
  return {epoch_of(X509_get0_notBefore(certificate)), epoch_of(X509_get0_notAfter(certificate))};
}

std::string certificate_subject(const X509* certificate) {
  BioHandle out = bio_for_writing();
  // The flags Fast DDS 2.9's PKI-DH prints the subject with.
  X509_NAME_print_ex(out.get(), X509_get_subject_name(certificate), 0,
                     XN_FLAG_RFC2253 & ~ASN1_STRFLGS_ESC_MSB);
  return bio_text(out.get());
}

}  // namespace covernet::security
