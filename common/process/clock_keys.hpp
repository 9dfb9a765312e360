#pragma once
// Where the clock keys of a run live (docs/security.md#clock-and-step-reports):
// the launcher makes a random run key and gives each agent process its own
// key, HMAC-SHA256(run key, agent id), in $COVERNET_CLOCK_KEY; agents the
// launcher does not start (`covernet run --no-spawn`, systemd units) read
// <dir>/<id>.key from $COVERNET_CLOCK_KEY_DIR instead.

#include <atomic>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "dds/mac_key.hpp"

namespace covernet::process {

inline constexpr const char* kClockKeyEnv = "COVERNET_CLOCK_KEY";
inline constexpr const char* kClockKeyDirEnv = "COVERNET_CLOCK_KEY_DIR";

// A clock key that cannot be read or is not one (exit code 2).
class ClockKeyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// This agent's key from the environment. A key folder whose <id>.key does
// not exist yet is waited for (the clock writes it when it starts, and the
// agents may start first) until `stop` turns true. Throws ClockKeyError
// naming what is wrong.
dds::MacKey agent_clock_key(const std::string& id, const std::atomic<bool>* stop = nullptr);

// <dir>/run.key if it exists (0600, 64 hex digits), else a new random run key
// written there: a run folder keeps its keys, so agents provisioned with
// their key files once can take part in every run of it.
dds::MacKey load_or_create_run_key(const std::filesystem::path& dir);
// Writes <dir>/<id>.key (0600) for each agent.
void write_agent_key_files(const std::filesystem::path& dir, const dds::MacKey& run_key,
                           const std::vector<std::string>& agents);

}  // namespace covernet::process
