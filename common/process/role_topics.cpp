#include "process/role_topics.hpp"

#include "core/step/agent_roles.hpp"
#include "dds/topic_names.hpp"

namespace covernet::process {

namespace topic = dds::topic;

namespace {
std::string every(std::string_view base) { return topic::to(base, "*"); }
std::string name(std::string_view t) { return std::string(t); }
}  // namespace

RoleTopics agent_topics(const core::AgentSpec& agent) {
  RoleTopics t;
  t.publish = {every(topic::envelope), name(topic::step_done), name(topic::agent_alive)};
  t.subscribe = {topic::clock_tick_to(agent.id), topic::envelope_to(agent.id)};
  if (agent.role == core::kGroundStationRole) {
    t.publish.insert(t.publish.end(),
                     {name(topic::mscr_status), name(topic::coverage_status), name(topic::link_status)});
    // The dashboard's monitor reads every agent's envelopes (its own among them) and step reports.
    t.subscribe = {topic::clock_tick_to(agent.id), every(topic::envelope), name(topic::step_done)};
  }
  return t;
}

RoleTopics clock_topics() {
  return {{every(topic::clock_tick), every(topic::envelope)},
          {name(topic::step_done), name(topic::agent_alive)}};
}

RoleTopics discovery_server_topics() { return {}; }

std::vector<MissionProcess> mission_processes(const std::vector<core::AgentSpec>& agents) {
  std::vector<MissionProcess> processes;
  processes.reserve(agents.size() + 2);
  for (const core::AgentSpec& a : agents) processes.push_back({a.id, a.role, agent_topics(a)});
  processes.push_back({kClockProcessId, kClockProcessRole, clock_topics()});
  processes.push_back({kDiscoveryServerProcessId, kDiscoveryServerProcessRole, discovery_server_topics()});
  return processes;
}

}  // namespace covernet::process
