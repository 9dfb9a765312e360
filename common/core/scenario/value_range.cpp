#include "core/scenario/value_range.hpp"

#include <charconv>
#include <cmath>

namespace covernet::core {

std::string format_number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

std::string ValueRange::describe() const {
  return std::string(low_closed_ ? "[" : "(") + format_number(low_) + ", " + format_number(high_) +
         (high_closed_ ? "]" : ")");
}

}  // namespace covernet::core
