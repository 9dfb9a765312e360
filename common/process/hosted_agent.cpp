#include "process/hosted_agent.hpp"
#include "process/clock_keys.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>

namespace covernet::process {

void require_agent(const std::vector<core::AgentSpec>& agents, const AgentProcessOptions& o) {
  const auto spec = std::find_if(agents.begin(), agents.end(), [&](const auto& a) { return a.id == o.id; });
  if (spec == agents.end() || spec->role != o.role) {
    throw WrongAgentError("'" + o.id + "' is not a " + o.role + " of this mission");
  }
}

std::unique_ptr<core::SqliteBundleStore> open_agent_store(const AgentProcessOptions& o) {
  std::filesystem::create_directories(o.stores());
  const std::filesystem::path path = o.stores() / (o.id + ".db");
  auto store = std::make_unique<core::SqliteBundleStore>(path);
  spdlog::info("{}: store {} holds {} bundles", o.id, path.string(), store->size());
  return store;
}

std::unique_ptr<core::PublishedStepsLog> open_published_steps_log(const AgentProcessOptions& o) {
  std::filesystem::create_directories(o.stores());
  return std::make_unique<core::PublishedStepsLog>(o.stores() / (o.id + "-published.db"));
}

std::unique_ptr<dds::Participant> open_agent_participant(const AgentProcessOptions& o) {
  dds::ParticipantOptions options;
  options.name = dds::participant_name_for(o.id);
  options.security = dds::security_from_env(o.id);
  return std::make_unique<dds::Participant>(options);
}

void host_field_agent(const dds::Participant& participant, core::Agent& agent, core::Batchable& store,
                      const AgentProcessOptions& o, const std::atomic<bool>& stop,
                      const std::function<void(dds::LockstepAgentHost&)>& configure) {
  const std::unique_ptr<core::PublishedStepsLog> log = open_published_steps_log(o);
  dds::LockstepAgentHost host(participant, agent, o.clock_mode, agent_clock_key(o.id, &stop));
  host.keep_published_steps(log.get(), {&store});
  if (configure) configure(host);
  host.stop_when(&stop);
  host.run();
}

}  // namespace covernet::process
