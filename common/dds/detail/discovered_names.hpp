#pragma once
// Internal: the name each live participant announced in discovery, learned by
// the participant's listener (Fast DDS calls it from its own threads, hence
// the mutex). A name announced by a second live participant is reported: a
// restarted process does that until its predecessor's lease ends, a rogue
// does it to speak as another process.

#include <map>
#include <mutex>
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

 private:
  void remove(const ParticipantKey& key);

  mutable std::mutex mutex_;
  std::map<ParticipantKey, std::string> names_;
};

}  // namespace covernet::dds::detail
