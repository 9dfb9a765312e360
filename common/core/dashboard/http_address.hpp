#pragma once
// The dashboard's `--http ADDR:PORT` value. Port 0 asks for any free port.

#include <cstdint>
#include <string>

namespace covernet::core {

struct HttpAddress {
  std::string host = "127.0.0.1";
  std::uint16_t port = 8470;
  std::string url() const;  // http://host:port/
};

// Throws std::invalid_argument saying what is wrong ("ADDR:PORT expected",
// port out of 0..65535).
HttpAddress parse_http_address(const std::string& text);

}  // namespace covernet::core
