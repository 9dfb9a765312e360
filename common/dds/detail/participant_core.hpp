#pragma once
// Internal: the Fast DDS entities behind a Participant, shared by its endpoints so that
// the DomainParticipant is deleted only after the last writer/reader (Fast DDS refuses
// to delete a participant that still has entities, and leaks it if we ignore that).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "dds/detail/discovered_names.hpp"
#include "dds/detail/subject_prefix.hpp"
#include "dds/participant.hpp"
#include "dds/participant_key.hpp"

namespace eprosima::fastdds::dds {
class DomainParticipant;
class Publisher;
class Subscriber;
class Topic;
class TopicDataType;
}  // namespace eprosima::fastdds::dds

namespace covernet::dds::detail {

class ParticipantCore {
 public:
  ParticipantCore(std::filesystem::path profile_file, std::uint32_t domain_id, std::string name,
                  const std::optional<SecurityIdentity>& security);
  ~ParticipantCore();

  ParticipantCore(const ParticipantCore&) = delete;
  ParticipantCore& operator=(const ParticipantCore&) = delete;

  /// The topic `name` carrying `type`, created (and the type registered) on first use.
  /// Topics are reference-counted because a participant may both write and read one.
  eprosima::fastdds::dds::Topic& acquire_topic(const std::string& name,
                                               std::unique_ptr<eprosima::fastdds::dds::TopicDataType> type);
  void release_topic(const std::string& name);

  eprosima::fastdds::dds::DomainParticipant& participant() const { return *participant_; }
  eprosima::fastdds::dds::Publisher& publisher() const { return *publisher_; }
  eprosima::fastdds::dds::Subscriber& subscriber() const { return *subscriber_; }

  std::uint32_t domain_id() const { return domain_id_; }
  const std::filesystem::path& profile_file() const { return profile_file_; }
  const std::string& name() const { return name_; }
  bool secured() const { return prefixes_ != nullptr; }
  /// Whether participant `writer` may speak as process `claimed` (SenderCheck).
  bool genuine(const std::string& claimed, const ParticipantKey& writer) const;
  /// The same without waiting for late discovery: nullopt while it cannot tell.
  std::optional<bool> genuine_now(const std::string& claimed, const ParticipantKey& writer) const;

 private:
  void check_own_prefix(const std::optional<SecurityIdentity>& security);
  void factory_delete();

  struct TopicEntry {
    eprosima::fastdds::dds::Topic* topic = nullptr;
    std::size_t users = 0;
  };

  std::filesystem::path profile_file_;
  std::uint32_t domain_id_;
  std::string name_;
  DiscoveredNames names_;                      // plain mode: who announced which name
  std::unique_ptr<SubjectPrefixes> prefixes_;  // secure mode: the authenticated prefixes
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex topics_mutex_;  // never held while calling into an entity that has a listener
  std::map<std::string, TopicEntry, std::less<>> topics_;
};

}  // namespace covernet::dds::detail
