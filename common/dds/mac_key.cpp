#include "dds/mac_key.hpp"

#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/hmac.h>
#include <openssl/rand.h>

#include <cctype>
#include <stdexcept>

namespace covernet::dds {

MacKey MacKey::random() {
  MacKey key;
  if (RAND_bytes(key.bytes_.data(), static_cast<int>(key.bytes_.size())) != 1) {
    throw std::runtime_error("cannot make a clock key: the random source (OpenSSL RAND_bytes) failed");
  }
  return key;
}

namespace {
int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}
}  // namespace

std::optional<MacKey> MacKey::from_hex(std::string_view hex) {
  hex = trimmed(hex);
  if (hex.size() != 2 * kBytes) return std::nullopt;
  MacKey key;
  for (std::size_t i = 0; i < kBytes; ++i) {
    const int hi = hex_digit(hex[2 * i]);
    const int lo = hex_digit(hex[2 * i + 1]);
    if (hi < 0 || lo < 0) return std::nullopt;
    key.bytes_[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return key;
}

std::string MacKey::hex() const {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  out.reserve(2 * kBytes);
  for (const std::uint8_t b : bytes_) {
    out.push_back(kDigits[b >> 4]);
    out.push_back(kDigits[b & 0xf]);
  }
  return out;
}

MacKey::Mac MacKey::mac(std::string_view data) const {
  Mac out{};
  unsigned int length = 0;
  if (HMAC(EVP_sha256(), bytes_.data(), static_cast<int>(bytes_.size()),
           reinterpret_cast<const unsigned char*>(data.data()), data.size(), out.data(),
           &length) == nullptr ||
      length != out.size()) {
    throw std::runtime_error("HMAC-SHA256 (OpenSSL) failed");
  }
  return out;
}

MacKey MacKey::derive(std::string_view label) const {
  MacKey key;
  key.bytes_ = mac(label);
  return key;
}

bool MacKey::verify(std::string_view data, const std::vector<std::uint8_t>& mac_bytes) const {
  if (mac_bytes.size() != sizeof(Mac)) return false;
  const Mac expected = mac(data);
  return CRYPTO_memcmp(expected.data(), mac_bytes.data(), expected.size()) == 0;
}

}  // namespace covernet::dds
