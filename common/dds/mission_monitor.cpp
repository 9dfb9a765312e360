#include "dds/mission_monitor.hpp"

#include <chrono>
#include <vector>

#include "covernet.h"
#include "dds/detail/undecided_samples.hpp"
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
  // The dashboard shows no forged motion, hop or counters (the agents and the
  // clock count those as impostors); samples not yet checkable wait here.
  detail::UndecidedSamples<msg::Envelope> undecided_envelopes;
  detail::UndecidedSamples<msg::StepDone> undecided_done;
};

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
    if (!poll(false)) io_->done.wait(20ms);
  }
  poll(true);
}

bool MissionMonitor::poll(bool final) {
  std::vector<msg::Envelope> arrived;
  std::vector<msg::StepDone> arrived_done;
  std::vector<ParticipantKey> envelope_writers;
  std::vector<ParticipantKey> done_writers;
  for (Reader<msg::Envelope>& r : io_->envelopes) r.take(arrived, envelope_writers);
  io_->done.take(arrived_done, done_writers);
  const bool any = !arrived.empty() || !arrived_done.empty();
  const std::vector<msg::Envelope> envelopes = io_->undecided_envelopes.sort_out(
      arrived, envelope_writers, io_->senders, [](const msg::Envelope& e) { return e.from(); }, final);
  const std::vector<msg::StepDone> done = io_->undecided_done.sort_out(
      arrived_done, done_writers, io_->senders, [](const msg::StepDone& d) { return d.source(); }, final);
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
  return any;
}

}  // namespace covernet::dds
