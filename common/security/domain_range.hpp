#pragma once
// The DDS domain ids key material is valid for: governance and every
// permissions grant name the same range.

#include <string>
#include <string_view>

namespace covernet::security {

// The highest domain id Fast DDS accepts (its port arithmetic ends there).
inline constexpr int kHighestDomainId = 232;

struct DomainRange {
  int min = 0;
  int max = kHighestDomainId;
};

// "A-B" with 0 <= A <= B <= 232, or a single id "A". Throws SecurityError saying what is wrong.
DomainRange parse_domain_range(std::string_view text);

std::string to_string(const DomainRange& range);  // "A-B"

}  // namespace covernet::security
