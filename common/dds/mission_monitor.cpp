#include "dds/mission_monitor.hpp"

#include <chrono>
#include <vector>

#include "covernet.h"
#include "dds/envelope_conversion.hpp"
#include "dds/lockstep_agent_host.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"
#include "dds/sender_check.hpp"
#include "dds/topic_names.hpp"
#include "dds/typed_reader.hpp"

namespace covernet::dds {

using namespace std::chrono_literals;

// Same QoS as the agents' own readers: reliable, so no segment is missed
// (a missed one would misplace an agent until its next change). Its deep
// reader history acknowledges at once, so writers never wait for it.
// Envelopes travel on their recipient's topic, so it reads each agent's.
struct MissionMonitor::Endpoints {
  Endpoints(const Participant& p, const std::vector<std::string>& agents)
      : done(p, topic::step_done, reliable_stream()), senders(p) {
    envelopes.reserve(agents.size());
    for (const std::string& a : agents) envelopes.emplace_back(p, topic::envelope_to(a), reliable_stream());
  }
  std::vector<Reader<msg::Envelope>> envelopes;
  Reader<msg::StepDone> done;
  SenderCheck senders;
};

namespace {
// Keeps what its claimed sender wrote: the dashboard shows no forged motion,
// hop or counters (the agents and the clock count those as impostors).
template <class T, class ClaimedSender>
void keep_genuine(std::vector<T>& samples, const std::vector<ParticipantKey>& writers,
                  const SenderCheck& senders, ClaimedSender claimed) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!senders.genuine(claimed(samples[i]), writers[i])) continue;
    // Never a self-move: a generated type's move assignment empties its target.
    if (kept != i) samples[kept] = std::move(samples[i]);
    ++kept;
  }
  samples.resize(kept);
}
}  // namespace

MissionMonitor::MissionMonitor(const Participant& participant, const std::vector<std::string>& agents,
                               MissionMonitorCallbacks callbacks)
    : callbacks_(std::move(callbacks)), io_(std::make_unique<Endpoints>(participant, agents)) {
  thread_ = std::thread([this] { run(); });
}

MissionMonitor::~MissionMonitor() {
  stop_ = true;
  thread_.join();
}

void MissionMonitor::run() {
  while (!stop_) {
    // Every step ends in step-done reports, so they are what to wake on.
    if (!poll()) io_->done.wait(20ms);
  }
  poll();
}

bool MissionMonitor::poll() {
  std::vector<msg::Envelope> envelopes;
  std::vector<msg::StepDone> done;
  std::vector<ParticipantKey> envelope_writers;
  std::vector<ParticipantKey> done_writers;
  for (Reader<msg::Envelope>& r : io_->envelopes) r.take(envelopes, envelope_writers);
  io_->done.take(done, done_writers);
  keep_genuine(envelopes, envelope_writers, io_->senders, [](const msg::Envelope& e) { return e.from(); });
  keep_genuine(done, done_writers, io_->senders, [](const msg::StepDone& d) { return d.source(); });
  for (const msg::Envelope& e : envelopes) {
    const auto kind = e.body()._d();
    const bool hop = kind == msg::BUNDLE_MSG || kind == msg::CUSTODY_ACK_MSG;
    if (kind != msg::TELEMETRY_MSG && !(hop && callbacks_.hop)) continue;
    std::string error;
    std::optional<core::Envelope> env = from_idl(e, error);
    if (!env) {
      ++malformed_;
      continue;
    }
    if (hop) {
      callbacks_.hop(*env);
    } else if (callbacks_.telemetry) {
      callbacks_.telemetry(env->from, std::get<core::Telemetry>(env->payload), env->sent_at);
    }
  }
  for (const msg::StepDone& d : done) {
    if (d.step() == kReadyStep) continue;
    if (callbacks_.step_done) callbacks_.step_done(d.source(), d.step(), from_idl(d.counters()));
  }
  return !envelopes.empty() || !done.empty();
}

}  // namespace covernet::dds
