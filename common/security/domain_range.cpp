#include "security/domain_range.hpp"

#include <charconv>

#include "security/security_error.hpp"

namespace covernet::security {

namespace {
int domain_id(std::string_view text, std::string_view whole) {
  int id = -1;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), id);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || id < 0 ||
      id > kHighestDomainId) {
    throw SecurityError("domain range '" + std::string(whole) + "': '" + std::string(text) +
                        "' is no domain id (0 to " + std::to_string(kHighestDomainId) + ")");
  }
  return id;
}
}  // namespace

DomainRange parse_domain_range(std::string_view text) {
  const std::size_t dash = text.find('-');
  if (dash == std::string_view::npos) {
    const int id = domain_id(text, text);
    return {id, id};
  }
  const DomainRange range{domain_id(text.substr(0, dash), text), domain_id(text.substr(dash + 1), text)};
  if (range.min > range.max) {
    throw SecurityError("domain range '" + std::string(text) + "': the first id must not exceed the last");
  }
  return range;
}

std::string to_string(const DomainRange& range) {
  return std::to_string(range.min) + "-" + std::to_string(range.max);
}

}  // namespace covernet::security
