#include "security/smime_document.hpp"

#include <openssl/err.h>

#include "security/memory_bio.hpp"
#include "security/openssl_error.hpp"

namespace covernet::security {

std::string sign_document(std::string_view text, const CertificateAuthority& signer) {
  // Detached, so the document stays readable text; streamed, so the content is
  // read once, while SMIME_write_PKCS7 writes it.
  constexpr int kFlags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  BioHandle in = bio_reading(text);
  Pkcs7Handle p7(PKCS7_sign(signer.certificate.get(), signer.key.get(), nullptr, in.get(), kFlags));
  if (!p7) throw_openssl_error("cannot sign a document");
  BioHandle out = bio_for_writing();
  if (SMIME_write_PKCS7(out.get(), p7.get(), in.get(), kFlags) != 1) {
    throw_openssl_error("cannot write a signed document");
  }
  return bio_text(out.get());
}

namespace {
DocumentFault fault_of(unsigned long error) {
  const int reason = ERR_GET_REASON(error);
  if (ERR_GET_LIB(error) == ERR_LIB_PKCS7 && reason == PKCS7_R_CERTIFICATE_VERIFY_ERROR) {
    return DocumentFault::other_signer;
  }
  if (ERR_GET_LIB(error) == ERR_LIB_PKCS7 && reason == PKCS7_R_SIGNER_CERTIFICATE_NOT_FOUND) {
    return DocumentFault::other_signer;
  }
  return DocumentFault::altered;
}
}  // namespace

VerifiedDocument verify_document(std::string_view smime, X509* ca) {
  VerifiedDocument verified;
  BioHandle in = bio_reading(smime);
  BIO* content_raw = nullptr;
  Pkcs7Handle p7(SMIME_read_PKCS7(in.get(), &content_raw));
  BioHandle content(content_raw);
  if (!p7) {
    verified.fault = DocumentFault::not_smime;
    verified.reason = take_openssl_errors();
    return verified;
  }
  StoreHandle store(X509_STORE_new());
  if (!store || X509_STORE_add_cert(store.get(), ca) != 1)
    throw_openssl_error("cannot hold a CA certificate");
  BioHandle out = bio_for_writing();
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content.get(), out.get(), PKCS7_TEXT) != 1) {
    verified.fault = fault_of(ERR_peek_last_error());
    verified.reason = take_openssl_errors();
    return verified;
  }
  verified.content = bio_text(out.get());
  return verified;
}

}  // namespace covernet::security
