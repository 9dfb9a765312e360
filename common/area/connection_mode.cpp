#include "area/connection_mode.hpp"

#include <stdexcept>
#include <string>

namespace covernet::core {

std::string_view to_string(ConnectionMode mode) {
  switch (mode) {
    case ConnectionMode::full_fixed:
      return "full_fixed";
    case ConnectionMode::mobile_intermittent:
      return "mobile_intermittent";
    case ConnectionMode::fixed_intermittent:
      return "fixed_intermittent";
  }
  return "?";
}

ConnectionMode parse_connection_mode(std::string_view name) {
  for (ConnectionMode m : {ConnectionMode::full_fixed, ConnectionMode::mobile_intermittent,
                           ConnectionMode::fixed_intermittent}) {
    if (name == to_string(m)) return m;
  }
  throw std::invalid_argument("unknown connection mode '" + std::string(name) +
                              "' (allowed: full_fixed, mobile_intermittent, fixed_intermittent)");
}

double default_range(ConnectionMode mode) {
  switch (mode) {
    case ConnectionMode::full_fixed:
      return 724.0;
    case ConnectionMode::mobile_intermittent:
      return 362.0;
    case ConnectionMode::fixed_intermittent:
      return 100.0;
  }
  return 0.0;
}

}  // namespace covernet::core
