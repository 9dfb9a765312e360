#pragma once
// The period a certificate or a permissions grant is valid, and how its ends
// are written for people (UTC).

#include <ctime>
#include <string>

namespace covernet::security {

struct Validity {
  std::time_t not_before = 0;
  std::time_t not_after = 0;
};

// How far before `now` key material starts to be valid: clocks of the hosts
// of a deployment differ a little.
inline constexpr std::time_t kClockSkewAllowance = 3600;

// From `now` minus the skew allowance to `days` days after `now`.
Validity validity_for_days(std::time_t now, int days);

// "2026-12-18T07:00:00Z".
std::string utc_timestamp(std::time_t t);
// "2026-12-18".
std::string utc_date(std::time_t t);

}  // namespace covernet::security
