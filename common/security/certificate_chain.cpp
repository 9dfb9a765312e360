#include "security/certificate_chain.hpp"

#include "security/openssl_error.hpp"

namespace covernet::security {

namespace {
bool names_another_issuer(int error) {
  return error == X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT_LOCALLY ||
         error == X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT || error == X509_V_ERR_CERT_SIGNATURE_FAILURE ||
         error == X509_V_ERR_DEPTH_ZERO_SELF_SIGNED_CERT || error == X509_V_ERR_SELF_SIGNED_CERT_IN_CHAIN ||
         error == X509_V_ERR_UNABLE_TO_VERIFY_LEAF_SIGNATURE;
}
}  // namespace

ChainVerdict verify_signed_by(X509* certificate, X509* ca) {
  StoreHandle store(X509_STORE_new());
  if (!store || X509_STORE_add_cert(store.get(), ca) != 1)
    throw_openssl_error("cannot hold a CA certificate");
  StoreContextHandle context(X509_STORE_CTX_new());
  if (!context || X509_STORE_CTX_init(context.get(), store.get(), certificate, nullptr) != 1) {
    throw_openssl_error("cannot prepare a certificate check");
  }
  X509_STORE_CTX_set_flags(context.get(), X509_V_FLAG_CHECK_SS_SIGNATURE | X509_V_FLAG_POLICY_CHECK);
  ChainVerdict verdict;
  verdict.trusted = X509_verify_cert(context.get()) == 1;
  take_openssl_errors();
  if (!verdict.trusted) {
    const int error = X509_STORE_CTX_get_error(context.get());
    verdict.other_issuer = names_another_issuer(error);
    verdict.reason = X509_verify_cert_error_string(error);
  }
  return verdict;
}

}  // namespace covernet::security
