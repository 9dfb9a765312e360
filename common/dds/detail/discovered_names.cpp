#include "dds/detail/discovered_names.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>

namespace covernet::dds::detail {

namespace {
ParticipantKey key_of(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
  ParticipantKey key{};
  std::copy(std::begin(prefix.value), std::end(prefix.value), key.begin());
  return key;
}
}  // namespace

void DiscoveredNames::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                               eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) {
  using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
  const ParticipantKey key = key_of(info.info.m_guid.guidPrefix);
  switch (info.status) {
    case Status::DISCOVERED_PARTICIPANT:
    case Status::CHANGED_QOS_PARTICIPANT:
      add(key, info.info.m_participantName.to_string());
      break;
    case Status::REMOVED_PARTICIPANT:
    case Status::DROPPED_PARTICIPANT:
      remove(key);
      break;
  }
}

void DiscoveredNames::add(const ParticipantKey& key, const std::string& name) {
  std::lock_guard lock(mutex_);
  const auto [it, inserted] = names_.emplace(key, name);
  added_.notify_all();
  if (!inserted) {
    it->second = name;
    return;
  }
  for (const auto& [other, other_name] : names_) {
    if (other != key && other_name == name) {
      spdlog::warn(
          "dds: participant {} announces the name '{}' that live participant {} has too (a restart, "
          "until the predecessor's lease ends, or an impostor)",
          to_string(key), name, to_string(other));
      break;
    }
  }
}

void DiscoveredNames::remove(const ParticipantKey& key) {
  std::lock_guard lock(mutex_);
  names_.erase(key);
}

bool DiscoveredNames::announced(const ParticipantKey& key, const std::string& name) const {
  std::unique_lock lock(mutex_);
  auto it = names_.find(key);
  if (it == names_.end() && !unreported_.contains(key)) {
    if (!added_.wait_for(lock, kLateDiscovery, [&] { return names_.contains(key); })) {
      unreported_.insert(key);
    }
    it = names_.find(key);
  }
  return it != names_.end() && it->second == name;
}

}  // namespace covernet::dds::detail

namespace covernet::dds::detail {

std::optional<bool> DiscoveredNames::announced_now(const ParticipantKey& key, const std::string& name) const {
  std::lock_guard lock(mutex_);
  const auto it = names_.find(key);
  if (it == names_.end()) return std::nullopt;
  return it->second == name;
}

}  // namespace covernet::dds::detail
