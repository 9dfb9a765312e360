#include "dds/heartbeat.hpp"

#include <cerrno>
#include <cstdlib>
#include <string>

#include "dds/error.hpp"

namespace covernet::dds {

std::chrono::milliseconds heartbeat_period() {
  const char* env = std::getenv(kHeartbeatEnv);
  if (env == nullptr || *env == '\0') return std::chrono::milliseconds(kDefaultHeartbeatMs);
  char* end = nullptr;
  errno = 0;
  const long ms = std::strtol(env, &end, 10);
  if (errno != 0 || end == env || *end != '\0' || ms < 1 || ms > 10000) {
    throw ConfigError(std::string("$") + kHeartbeatEnv + "='" + env +
                      "' is not a heartbeat period in milliseconds in [1, 10000]");
  }
  return std::chrono::milliseconds(ms);
}

}  // namespace covernet::dds
