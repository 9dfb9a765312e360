#include "dds/agent_liveliness.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <map>
#include <thread>
#include <utility>

#include <spdlog/spdlog.h>
#include <fastdds/dds/core/status/LivelinessChangedStatus.hpp>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "covernet.h"
#include "covernetPubSubTypes.h"
#include "dds/detail/participant_core.hpp"
#include "dds/error.hpp"
#include "dds/participant.hpp"
#include "dds/topic_names.hpp"

namespace fdds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

namespace covernet::dds {

namespace {
const std::string kTopic(topic::agent_alive);

// Seconds and nanoseconds apart: Fast DDS loops forever on nanoseconds >= 1e9.
eprosima::fastrtps::Duration_t millis(int ms) {
  return eprosima::fastrtps::Duration_t(ms / 1000, static_cast<std::uint32_t>(ms % 1000) * 1'000'000u);
}

fdds::LivelinessQosPolicy liveliness() {
  fdds::LivelinessQosPolicy p;
  // MANUAL_BY_TOPIC, asserted by the beacon's own thread: AUTOMATIC liveliness
  // of a SIGKILLed process was never reported lost by Fast DDS 2.9 here (only
  // its participant's 20 s lease would end it).
  p.kind = fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS;
  p.lease_duration = millis(kAgentLeaseMs);
  p.announcement_period = millis(kAgentAssertMs);
  return p;
}

std::string handle_key(const fdds::InstanceHandle_t& h) {
  std::string key(16, '\0');
  for (std::size_t i = 0; i < key.size(); ++i) key[i] = static_cast<char>(h.value[i]);
  return key;
}
// A publication handle is the writer's GUID: its participant's prefix first.
ParticipantKey writer_key(const fdds::InstanceHandle_t& h) {
  ParticipantKey key{};
  for (std::size_t i = 0; i < key.size(); ++i) key[i] = h.value[i];
  return key;
}
}  // namespace

struct AgentAliveBeacon::Impl {
  std::shared_ptr<detail::ParticipantCore> core;
  fdds::DataWriter* writer = nullptr;
  std::mutex mutex;
  std::condition_variable wake;
  bool stop = false;
  std::thread asserter;
};

AgentAliveBeacon::AgentAliveBeacon(const Participant& participant, const std::string& agent)
    : impl_(std::make_unique<Impl>()) {
  impl_->core = participant.core();
  fdds::Topic& topic = impl_->core->acquire_topic(kTopic, std::make_unique<msg::HeaderPubSubType>());
  fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
  q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  q.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = 1;
  q.data_sharing().off();
  q.liveliness(liveliness());
  impl_->writer = impl_->core->publisher().create_datawriter(&topic, q);
  if (impl_->writer == nullptr) {
    impl_->core->release_topic(kTopic);
    throw DdsError("could not create the liveliness beacon on " + kTopic);
  }
  msg::Header h;
  h.source(agent);
  if (!impl_->writer->write(&h)) throw DdsError("could not write the liveliness beacon of " + agent);
  impl_->asserter = std::thread([impl = impl_.get()] {
    std::unique_lock<std::mutex> lock(impl->mutex);
    while (!impl->wake.wait_for(lock, std::chrono::milliseconds(kAgentAssertMs),
                                [impl] { return impl->stop; })) {
      impl->writer->assert_liveliness();
    }
  });
}

std::size_t AgentAliveBeacon::matched_count() const {
  fdds::PublicationMatchedStatus status;
  impl_->writer->get_publication_matched_status(status);
  return static_cast<std::size_t>(status.current_count);
}

AgentAliveBeacon::~AgentAliveBeacon() {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->stop = true;
  }
  impl_->wake.notify_all();
  impl_->asserter.join();
  impl_->core->publisher().delete_datawriter(impl_->writer);
  impl_->core->release_topic(kTopic);
}

struct LivelinessMonitor::Impl : public fdds::DataReaderListener {
  std::shared_ptr<detail::ParticipantCore> core;
  fdds::DataReader* reader = nullptr;
  mutable std::mutex mutex;
  mutable std::condition_variable changed;
  std::map<std::string, std::string> agent_of;  // writer handle -> agent
  // Writer handle -> the agent its beacon claimed, not confirmed yet: Fast DDS
  // can hand over a beacon before it reports the participant that wrote it,
  // so the claim is checked again when it matters.
  std::map<std::string, std::pair<ParticipantKey, std::string>> unconfirmed;
  std::set<std::string> alive;      // writer handles Fast DDS reports alive now
  std::set<std::string> not_alive;  // writer handles whose liveliness is lost now
  std::set<std::string> watched;
  // Watched agents whose beacon lapsed, and when: lost once it stays so for
  // kAgentLossGraceMs (a SIGKILLed process never asserts again; one starved
  // of CPU for a moment does).
  std::map<std::string, std::chrono::steady_clock::time_point> lapsed;
  std::set<std::string> lost;
  // Fast DDS's own count of matched beacons not alive now, from its latest
  // report. Fast DDS 2.9 adds up the changes of several beacons reported at
  // once (the lease timer's thread and the receive thread update the status
  // without a lock) and names only the last beacon, so a beacon that came
  // alive can stay booked as lapsed for good; the count says
  // whether anything is not alive at all.
  std::int32_t not_alive_count = 0;
  // Writer handles no longer matched: their participant is gone (a killed
  // process's, once its lease ran out), so Fast DDS stops counting them not
  // alive; a lapse of such a beacon is a loss whatever the count says.
  std::set<std::string> unmatched;
  bool stop = false;
  std::thread confirmer;

  void on_data_available(fdds::DataReader* r) override {
    msg::Header h;
    fdds::SampleInfo info;
    while (r->take_next_sample(&h, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data) continue;
      // A beacon claiming another agent would let its writer's death
      // declare that agent lost.
      const ParticipantKey writer = writer_key(info.publication_handle);
      const std::string key = handle_key(info.publication_handle);
      const bool genuine = core->genuine(h.source(), writer);
      std::lock_guard<std::mutex> lock(mutex);
      if (!genuine) {
        unconfirmed[key] = {writer, h.source()};
        continue;
      }
      agent_of[key] = h.source();
      changed.notify_all();
      if (not_alive.count(key)) mark_lost(h.source());
    }
  }

  void on_liveliness_changed(fdds::DataReader*, const fdds::LivelinessChangedStatus& status) override {
    std::lock_guard<std::mutex> lock(mutex);
    const std::string key = handle_key(status.last_publication_handle);
    not_alive_count = status.not_alive_count;
    if (status.alive_count_change > 0) alive.insert(key);
    if (status.alive_count_change < 0) alive.erase(key);
    changed.notify_all();
    if (status.not_alive_count_change > 0) {
      not_alive.insert(key);
      if (const std::string* agent = agent_for(key)) mark_lost(*agent);
    } else if (status.alive_count_change > 0 && not_alive.erase(key)) {
      const auto agent = agent_of.find(key);
      if (agent == agent_of.end()) return;
      // The same beacon asserts again: the process was alive all along (starved of CPU, say).
      if (const auto l = lapsed.find(agent->second); l != lapsed.end()) {
        spdlog::info("clock: DDS liveliness of {} lapsed for {} ms and came back (not counted)",
                     agent->second,
                     std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() -
                                                                           l->second)
                         .count());
        lapsed.erase(l);
      }
      if (lost.erase(agent->second)) {
        spdlog::warn("clock: DDS liveliness of {} regained: its loss was false", agent->second);
      }
    }
  }

  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& status) override {
    if (status.current_count_change == 0) return;
    std::lock_guard<std::mutex> lock(mutex);
    const std::string key = handle_key(status.last_publication_handle);
    if (status.current_count_change > 0) {
      unmatched.erase(key);  // discovery lost the writer and found it again
      return;
    }
    unmatched.insert(key);
    // A writer can leave while Fast DDS still counts it alive (its
    // participant removed before its liveliness lease ran out, as after a
    // SIGKILL on a loaded machine): no lapse is reported then, so its
    // leaving is the lapse.
    if (const std::string* agent = agent_for(key)) mark_lost(*agent);
    changed.notify_all();
  }

  // Whether a beacon of `agent` is unmatched now. Under `mutex`.
  bool beacon_unmatched(const std::string& agent) const {
    return std::any_of(unmatched.begin(), unmatched.end(), [&](const std::string& key) {
      const auto of = agent_of.find(key);
      return of != agent_of.end() && of->second == agent;
    });
  }

  // The agent whose beacon `key` is, confirming a pending claim now; null if
  // unknown (its sample not read yet) or not genuine. Under `mutex`.
  const std::string* agent_for(const std::string& key) {
    if (const auto agent = agent_of.find(key); agent != agent_of.end()) return &agent->second;
    const auto claim = unconfirmed.find(key);
    if (claim == unconfirmed.end()) return nullptr;
    const auto [writer, claimed] = claim->second;
    unconfirmed.erase(claim);
    if (!core->genuine(claimed, writer)) {
      spdlog::warn(
          "clock: ignored the loss of a liveliness beacon claiming to be '{}' from another participant",
          claimed);
      return nullptr;
    }
    return &(agent_of[key] = claimed);
  }

  // Counts only for a watched agent: see LivelinessMonitor::watch.
  void mark_lost(const std::string& agent) {
    if (!watched.count(agent) || lost.count(agent)) return;
    lapsed.emplace(agent, std::chrono::steady_clock::now());
    changed.notify_all();
  }

  // The beacons of `agent` booked not alive, booked alive again. Under `mutex`.
  void forget_not_alive(const std::string& agent) {
    for (auto it = not_alive.begin(); it != not_alive.end();) {
      const auto of = agent_of.find(*it);
      if (of != agent_of.end() && of->second == agent) {
        alive.insert(*it);
        it = not_alive.erase(it);
      } else {
        ++it;
      }
    }
  }

  // The confirmer thread's loop: a lapse that lasts the grace is a loss,
  // unless Fast DDS counts no beacon not alive by then and the agent's beacon
  // is still matched (a killed process's beacon is unmatched once its
  // participant's lease ends, and then no longer counted not alive).
  void confirm_lapses() {
    std::unique_lock<std::mutex> lock(mutex);
    while (!stop) {
      auto next = std::chrono::steady_clock::time_point::max();
      const auto now = std::chrono::steady_clock::now();
      for (auto it = lapsed.begin(); it != lapsed.end();) {
        const auto due = it->second + std::chrono::milliseconds(kAgentLossGraceMs);
        if (due > now) {
          next = std::min(next, due);
          ++it;
          continue;
        }
        if (not_alive_count <= 0 && !beacon_unmatched(it->first)) {
          spdlog::info(
              "clock: DDS liveliness of {} lapsed, but Fast DDS counts no beacon not alive now: its report "
              "was mixed with another beacon's (not counted)",
              it->first);
          forget_not_alive(it->first);
          it = lapsed.erase(it);
          continue;
        }
        lost.insert(it->first);
        spdlog::info("clock: DDS liveliness of {} lost", it->first);
        it = lapsed.erase(it);
        changed.notify_all();
      }
      if (next == std::chrono::steady_clock::time_point::max()) {
        changed.wait(lock);
      } else {
        changed.wait_until(lock, next);
      }
    }
  }
};

LivelinessMonitor::LivelinessMonitor(const Participant& participant) : impl_(std::make_unique<Impl>()) {
  impl_->core = participant.core();
  fdds::Topic& topic = impl_->core->acquire_topic(kTopic, std::make_unique<msg::HeaderPubSubType>());
  fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
  q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  q.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  q.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
  q.data_sharing().off();
  q.liveliness(liveliness());
  fdds::StatusMask mask = fdds::StatusMask::none();
  mask << fdds::StatusMask::data_available() << fdds::StatusMask::liveliness_changed()
       << fdds::StatusMask::subscription_matched();
  impl_->reader = impl_->core->subscriber().create_datareader(&topic, q, impl_.get(), mask);
  if (impl_->reader == nullptr) {
    impl_->core->release_topic(kTopic);
    throw DdsError("could not create the liveliness monitor on " + kTopic);
  }
  impl_->confirmer = std::thread([impl = impl_.get()] { impl->confirm_lapses(); });
}

LivelinessMonitor::~LivelinessMonitor() {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->stop = true;
  }
  impl_->changed.notify_all();
  impl_->confirmer.join();
  // Detach the listener before deleting (it runs under the reader's lock).
  impl_->reader->set_listener(nullptr);
  impl_->core->subscriber().delete_datareader(impl_->reader);
  impl_->core->release_topic(kTopic);
}

void LivelinessMonitor::watch(const std::string& agent) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (!impl_->watched.insert(agent).second) return;
  for (const std::string& key : impl_->not_alive) {
    const std::string* of = impl_->agent_for(key);
    if (of && *of == agent) impl_->mark_lost(agent);
  }
}

void LivelinessMonitor::stop_watching() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->watched.clear();
  impl_->lapsed.clear();
}

std::set<std::string> LivelinessMonitor::lost() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->lost;
}

bool LivelinessMonitor::wait_alive(const std::string& agent, std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  return impl_->changed.wait_for(lock, timeout, [&] {
    for (const std::string& key : impl_->alive) {
      if (const auto a = impl_->agent_of.find(key); a != impl_->agent_of.end() && a->second == agent)
        return true;
    }
    return false;
  });
}

bool LivelinessMonitor::wait_lost(const std::string& agent, std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  return impl_->changed.wait_for(lock, timeout, [&] { return impl_->lost.count(agent) > 0; });
}

}  // namespace covernet::dds
