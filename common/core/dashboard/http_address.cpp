#include "core/dashboard/http_address.hpp"

#include <arpa/inet.h>

#include <stdexcept>

namespace covernet::core {

std::string HttpAddress::url() const {
  const bool v6 = host.find(':') != std::string::npos;
  return "http://" + (v6 ? "[" + host + "]" : host) + ":" + std::to_string(port) + "/";
}

HttpAddress parse_http_address(const std::string& text) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) {
    throw std::invalid_argument("'" + text + "': ADDR:PORT expected, e.g. 127.0.0.1:8470");
  }
  std::string host = text.substr(0, colon);
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  // A numeric address must be one (999.1.1.1 is not); names are resolved by the server.
  unsigned char buffer[sizeof(in6_addr)];
  const bool dotted = host.find_first_not_of("0123456789.") == std::string::npos;
  if (dotted && inet_pton(AF_INET, host.c_str(), buffer) != 1) {
    throw std::invalid_argument("'" + text + "': '" + host + "' is not an IPv4 address");
  }
  if (host.find(':') != std::string::npos && inet_pton(AF_INET6, host.c_str(), buffer) != 1) {
    throw std::invalid_argument("'" + text + "': '" + host + "' is not an IPv6 address");
  }
  const std::string port = text.substr(colon + 1);
  if (port.find_first_not_of("0123456789") != std::string::npos || port.size() > 5 ||
      std::stoul(port) > 65535) {
    throw std::invalid_argument("'" + text + "': port must be a number in 0..65535");
  }
  return HttpAddress{host, static_cast<std::uint16_t>(std::stoul(port))};
}

}  // namespace covernet::core
