#pragma once
// A 256-bit HMAC-SHA256 secret (OpenSSL): the launcher's per-run key and the
// per-agent keys derived from it, which authenticate the clock's messages
// without DDS Security (docs/security.md#clock-and-step-reports).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace covernet::dds {

class MacKey {
 public:
  static constexpr std::size_t kBytes = 32;
  using Mac = std::array<std::uint8_t, 32>;

  // From the operating system's random source; throws std::runtime_error if it fails.
  static MacKey random();
  // 64 hex digits (surrounding white space ignored), or nullopt.
  static std::optional<MacKey> from_hex(std::string_view hex);
  std::string hex() const;

  // HMAC-SHA256(this key, label): the key of one agent is derive(agent id).
  MacKey derive(std::string_view label) const;
  Mac mac(std::string_view data) const;
  // Constant-time comparison with mac(data).
  bool verify(std::string_view data, const std::vector<std::uint8_t>& mac) const;

 private:
  std::array<std::uint8_t, kBytes> bytes_{};
};

}  // namespace covernet::dds
