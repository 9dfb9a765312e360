#include "security/validity.hpp"

namespace covernet::security {

Validity validity_for_days(std::time_t now, int days) {
  return {now - kClockSkewAllowance, now + static_cast<std::time_t>(days) * 86400};
}

namespace {
std::string utc_formatted(std::time_t t, const char* format) {
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[32];
  const std::size_t n = std::strftime(text, sizeof text, format, &tm);
  return std::string(text, n);
}
}  // namespace

std::string utc_timestamp(std::time_t t) { return utc_formatted(t, "%Y-%m-%dT%H:%M:%SZ"); }
std::string utc_date(std::time_t t) { return utc_formatted(t, "%Y-%m-%d"); }

}  // namespace covernet::security
