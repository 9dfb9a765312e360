#include "dds/mission_monitor.hpp"

#include <chrono>
#include <vector>

#include "covernet.h"
#include "dds/envelope_conversion.hpp"
#include "dds/lockstep_agent_host.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"
#include "dds/topic_names.hpp"
#include "dds/typed_reader.hpp"

namespace covernet::dds {

using namespace std::chrono_literals;

// Same QoS as the agents' own readers: reliable, so no segment is missed
// (a missed one would misplace an agent until its next change). Its deep
// reader history acknowledges at once, so writers never wait for it.
struct MissionMonitor::Endpoints {
  explicit Endpoints(const Participant& p)
      : envelopes(p, topic::envelope, reliable_stream()), done(p, topic::step_done, reliable_stream()) {}
  Reader<msg::Envelope> envelopes;
  Reader<msg::StepDone> done;
};

MissionMonitor::MissionMonitor(const Participant& participant, MissionMonitorCallbacks callbacks)
    : callbacks_(std::move(callbacks)), io_(std::make_unique<Endpoints>(participant)) {
  thread_ = std::thread([this] { run(); });
}

MissionMonitor::~MissionMonitor() {
  stop_ = true;
  thread_.join();
}

void MissionMonitor::run() {
  while (!stop_) {
    if (!poll()) io_->envelopes.wait(20ms);
  }
  poll();
}

bool MissionMonitor::poll() {
  std::vector<msg::Envelope> envelopes;
  std::vector<msg::StepDone> done;
  io_->envelopes.take(envelopes);
  io_->done.take(done);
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
