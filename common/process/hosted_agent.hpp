#pragma once
// What every mission kind's process body does the same way: check that the
// id names an agent of this role, open its persistent store and its
// participant, and host a field agent on the bus until the clock says stop.

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/dtn/sqlite_bundle_store.hpp"
#include "core/lockstep/published_steps_log.hpp"
#include "core/mission/agent_spec.hpp"
#include "core/step/agent.hpp"
#include "core/step/agent_roles.hpp"
#include "dds/participant.hpp"
#include "process/agent_process_options.hpp"

namespace covernet::process {

// The id is not an agent of this role in the scenario: exit code 2.
class WrongAgentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws WrongAgentError unless `o.id` is one of `agents` with role `o.role`.
void require_agent(const std::vector<core::AgentSpec>& agents, const AgentProcessOptions& o);

// <run>/stores/<id>.db, created if needed.
std::unique_ptr<core::SqliteBundleStore> open_agent_store(const AgentProcessOptions& o);

// <run>/stores/<id>-published.db: what the agent publishes each step, for
// its successor after a kill (LockstepAgentHost::keep_published_steps).
std::unique_ptr<core::PublishedStepsLog> open_published_steps_log(const AgentProcessOptions& o);

// A participant named after the agent.
std::unique_ptr<dds::Participant> open_agent_participant(const AgentProcessOptions& o);

// Steps `agent` under the clock until it says stop or `stop` turns true,
// logging each step's publications before its writes to `store` are durable;
// `configure` may set up the host further.
void host_field_agent(const dds::Participant& participant, core::Agent& agent, core::Batchable& store,
                      const AgentProcessOptions& o, const std::atomic<bool>& stop,
                      const std::function<void(dds::LockstepAgentHost&)>& configure = {});

// What the ground station's body of each mission kind builds its station on.
struct GroundStationResources {
  std::unique_ptr<core::SqliteBundleStore> store;
  std::unique_ptr<dds::Participant> participant;
};

// The start of every mission kind's body: checks the id, opens its store and
// participant, and hosts a field agent (made by `mission.make_agent`) to the
// end. Returns the resources when `o` names the ground station instead,
// whose body differs per kind.
template <class Mission>
std::optional<GroundStationResources> host_unless_ground_station(
    const Mission& mission, const AgentProcessOptions& o, const std::atomic<bool>& stop,
    const std::function<void(dds::LockstepAgentHost&)>& configure = {}) {
  require_agent(mission.agents(), o);
  GroundStationResources r{open_agent_store(o), open_agent_participant(o)};
  if (o.role == core::kGroundStationRole) return r;
  const std::unique_ptr<core::Agent> agent = mission.make_agent(o.id, *r.store);
  host_field_agent(*r.participant, *agent, *r.store, o, stop, configure);
  return std::nullopt;
}

}  // namespace covernet::process
