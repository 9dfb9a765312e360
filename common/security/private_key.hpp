#pragma once
// The private keys of key material: EC P-256, the curve Fast DDS 2.9's PKI-DH
// signs with (ECDSA-SHA256), kept as unencrypted PKCS#8 PEM files of mode 0600.

#include <filesystem>
#include <string>

#include "security/openssl_handles.hpp"

namespace covernet::security {

// A fresh P-256 key pair.
KeyHandle generate_private_key();

// The key as PKCS#8 PEM text.
std::string private_key_pem(EVP_PKEY* key);

// Throws SecurityError naming `file` if it holds no private key.
KeyHandle read_private_key(const std::filesystem::path& file);

}  // namespace covernet::security
