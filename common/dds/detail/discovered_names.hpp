#pragma once
// Internal: the name each live participant announced in discovery, learned by
// the participant's listener (Fast DDS calls it from its own threads, hence
// the mutex). A name announced by a second live participant is reported: a
// restarted process does that until its predecessor's lease ends, a rogue
// does it to speak as another process. Fast DDS can deliver a participant's
// first samples before it reports that participant (discovery runs on its own
// receive thread): a lookup of a participant not reported yet waits for it a
// little, once per participant.

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "dds/participant_key.hpp"

namespace covernet::dds::detail {

class DiscoveredNames final : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  /// Our own participant, which discovery does not report.
  void add(const ParticipantKey& key, const std::string& name);
  /// True if the live participant `key` announced `name`.
  bool announced(const ParticipantKey& key, const std::string& name) const;
  /// The same without waiting: nullopt while discovery has not reported `key`.
  std::optional<bool> announced_now(const ParticipantKey& key, const std::string& name) const;

  /// How long a lookup waits for a participant discovery has not reported yet.
  static constexpr std::chrono::seconds kLateDiscovery{2};

 private:
  void remove(const ParticipantKey& key);

  mutable std::mutex mutex_;
  mutable std::condition_variable added_;
  std::map<ParticipantKey, std::string> names_;
  // Participants a lookup waited for in vain: never waited for again, so a
  // rogue's flood costs one wait, not one per sample.
  mutable std::set<ParticipantKey> unreported_;
};

}  // namespace covernet::dds::detail
