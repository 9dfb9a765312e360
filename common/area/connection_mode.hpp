#pragma once
// How SNs reach a GN (docs/model.md#connection-modes): always in range of a hovering GN, meeting a
// patrolling GN, or flying to a hovering GN whenever a batch is ready.

#include <string_view>

namespace covernet::core {

enum class ConnectionMode { full_fixed, mobile_intermittent, fixed_intermittent };

std::string_view to_string(ConnectionMode mode);
// Accepts exactly "full_fixed", "mobile_intermittent", "fixed_intermittent".
ConnectionMode parse_connection_mode(std::string_view name);
// The paper's communication range for each mode (Table 2): 724, 362, 100 m.
double default_range(ConnectionMode mode);

}  // namespace covernet::core
