#include "dds/participant.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <optional>
#include <system_error>
#include <utility>

#include <spdlog/spdlog.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/dds/topic/qos/TopicQos.hpp>

#include "dds/detail/participant_core.hpp"
#include "dds/error.hpp"
#include "security/process_files.hpp"

namespace fdds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

namespace covernet::dds {

namespace {

std::filesystem::path self_exe() {
  std::error_code ec;
  auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) {
    throw ConfigError("cannot resolve /proc/self/exe to locate the Fast DDS profile: " + ec.message() +
                      " (set " + kProfileEnv + ")");
  }
  return exe;
}

// Fast DDS keeps profiles in one process-global table and keeps the FIRST definition
// of each name: loading a second file that also defines covernet_participant "succeeds"
// but is silently ignored. So a process uses exactly one covernet profile file.
void load_profile_file_once(const std::filesystem::path& file) {
  static std::mutex mutex;
  static std::optional<std::filesystem::path> loaded;
  std::lock_guard lock(mutex);
  std::error_code ec;
  auto key = std::filesystem::weakly_canonical(file, ec);
  if (ec) key = file;
  if (loaded) {
    if (*loaded == key) return;
    throw ConfigError("this process already uses Fast DDS profile file " + loaded->string() +
                      "; it cannot switch to " + file.string() +
                      " (Fast DDS keeps the first definition of each profile name)");
  }
  if (const char* env = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE"); env != nullptr && *env != '\0') {
    auto other = std::filesystem::weakly_canonical(env, ec);
    if (ec || other != key) {
      spdlog::warn(
          "dds: FASTRTPS_DEFAULT_PROFILES_FILE={} is loaded after {}, so covernet's profiles "
          "win over any of the same name; set ${} to choose covernet's profile",
          env, key.string(), kProfileEnv);
    }
  }
  if (fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(key.string()) !=
      ReturnCode::RETCODE_OK) {
    throw ConfigError("Fast DDS could not load XML profile file " + file.string() +
                      " (malformed XML or an invalid element; Fast DDS logs the details)");
  }
  loaded = key;
}

// Fast DDS's builtin plugins with one process's files. Fast DDS 2.9 reports
// any fault in them only as "Cannot create participant due to initialization
// error", so they are checked here first and a fault is named.
security::ProcessFiles checked_files(const SecurityIdentity& identity) {
  try {
    return security::check_process_files(identity.dir, identity.process_id);
  } catch (const security::SecurityError& e) {
    throw ConfigError(std::string("DDS Security (key material ") + identity.dir.string() + ", process '" +
                      identity.process_id + "'): " + e.what());
  }
}

void add_security_properties(fdds::DomainParticipantQos& qos, const security::ProcessFiles& files) {
  const auto file_url = [](const std::filesystem::path& p) { return "file://" + p.string(); };
  auto& properties = qos.properties().properties();
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  properties.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  properties.emplace_back(auth + "identity_ca", file_url(files.identity_ca));
  properties.emplace_back(auth + "identity_certificate", file_url(files.identity_certificate));
  properties.emplace_back(auth + "private_key", file_url(files.private_key));
  properties.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  properties.emplace_back(access + "permissions_ca", file_url(files.permissions_ca));
  properties.emplace_back(access + "governance", file_url(files.governance));
  properties.emplace_back(access + "permissions", file_url(files.permissions));
  properties.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

ParticipantKey key_of(const fdds::DomainParticipant& participant) {
  ParticipantKey key{};
  const auto& prefix = participant.guid().guidPrefix.value;
  std::copy(std::begin(prefix), std::end(prefix), key.begin());
  return key;
}

}  // namespace

std::string participant_name_for(const std::string& process_id) { return "covernet-" + process_id; }

std::optional<SecurityIdentity> security_from_env(const std::string& process_id) {
  const char* dir = std::getenv(kSecurityDirEnv);
  if (dir == nullptr || *dir == '\0') return std::nullopt;
  return SecurityIdentity{std::filesystem::absolute(dir), process_id};
}

std::filesystem::path default_profile_file() {
  return self_exe().parent_path().parent_path() / "share" / "covernet" / "fastdds" / "covernet-localhost.xml";
}

std::filesystem::path resolve_profile_file(const std::optional<std::filesystem::path>& explicit_path) {
  std::filesystem::path path;
  std::string origin;
  if (explicit_path) {
    path = *explicit_path;
    origin = "given explicitly";
  } else if (const char* env = std::getenv(kProfileEnv); env != nullptr && *env != '\0') {
    path = env;
    origin = std::string("from $") + kProfileEnv;
  } else {
    path = default_profile_file();
    origin = std::string("default; set $") + kProfileEnv + " to use another";
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw ConfigError("Fast DDS profile file not found: " + path.string() + " (" + origin + ")");
  }
  return path;
}

std::uint32_t resolve_domain_id(std::optional<std::uint32_t> explicit_id) {
  if (explicit_id) {
    if (*explicit_id > kMaxDomainId) {
      throw ConfigError("DDS domain id " + std::to_string(*explicit_id) + " out of range [0, " +
                        std::to_string(kMaxDomainId) + "]");
    }
    return *explicit_id;
  }
  const char* env = std::getenv(kDomainEnv);
  if (env == nullptr || *env == '\0') return 0;
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(env, &end, 10);
  if (errno != 0 || end == env || *end != '\0' || value < 0 || value > static_cast<long>(kMaxDomainId)) {
    throw ConfigError(std::string("$") + kDomainEnv + "='" + env + "' is not a domain id in [0, " +
                      std::to_string(kMaxDomainId) + "]");
  }
  return static_cast<std::uint32_t>(value);
}

std::optional<std::uint32_t> resolve_participant_id() {
  const char* env = std::getenv(kParticipantIdEnv);
  if (env == nullptr || *env == '\0') return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(env, &end, 10);
  if (errno != 0 || end == env || *end != '\0' || value < 0 || value > 119) {
    throw ConfigError(std::string("$") + kParticipantIdEnv + "='" + env +
                      "' is not a participant id in [0, 119]");
  }
  return static_cast<std::uint32_t>(value);
}

namespace detail {

ParticipantCore::ParticipantCore(std::filesystem::path profile_file, std::uint32_t domain_id,
                                 std::string name, const std::optional<SecurityIdentity>& security)
    : profile_file_(std::move(profile_file)), domain_id_(domain_id), name_(std::move(name)) {
  load_profile_file_once(profile_file_);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(kParticipantProfile, qos) != ReturnCode::RETCODE_OK) {
    throw ConfigError(std::string("participant profile '") + kParticipantProfile + "' not found in " +
                      profile_file_.string());
  }
  qos.name(name_);
  if (const std::optional<std::uint32_t> id = resolve_participant_id()) {
    qos.wire_protocol().participant_id = static_cast<std::int32_t>(*id);
  }
  if (security) {
    const security::ProcessFiles files = checked_files(*security);
    add_security_properties(qos, files);
    prefixes_ = std::make_unique<SubjectPrefixes>(files.identity_certificate);
  }
  // The listener only learns names (on_participant_discovery is not masked);
  // no status of any entity reaches it.
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(domain_id_), qos, &names_,
                                             fdds::StatusMask::none());
  if (participant_ == nullptr) {
    throw DdsError("could not create DDS participant '" + name_ + "' in domain " +
                   std::to_string(domain_id_) + " from " + profile_file_.string() +
                   (security
                        ? " with DDS Security (its files passed covernet's checks; Fast DDS logs the details)"
                        : " (transport setup failed? Fast DDS logs the details)"));
  }
  names_.add(key_of(*participant_), name_);
  check_own_prefix(security);
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw DdsError("could not create publisher/subscriber for participant '" + name_ + "'");
  }
}

// PKI-DH gave us the prefix it derives from our certificate; if SubjectPrefixes
// derived another, every sender check would fail, so say so now.
void ParticipantCore::check_own_prefix(const std::optional<SecurityIdentity>& security) {
  if (!prefixes_) return;
  const ParticipantKey own = key_of(*participant_);
  const AuthenticatedPrefix& expected = prefixes_->own();
  if (std::equal(expected.begin(), expected.end(), own.begin()) &&
      prefixes_->of(security->process_id) == expected) {
    return;
  }
  factory_delete();
  throw DdsError("DDS Security: participant '" + name_ + "' got GUID prefix " + to_string(own) +
                 ", not the one its certificate subject gives; senders could not be checked");
}

bool ParticipantCore::genuine(const std::string& claimed, const ParticipantKey& writer) const {
  if (prefixes_) {
    const AuthenticatedPrefix expected = prefixes_->of(claimed);
    return std::equal(expected.begin(), expected.end(), writer.begin());
  }
  return names_.announced(writer, participant_name_for(claimed));
}

std::optional<bool> ParticipantCore::genuine_now(const std::string& claimed, const ParticipantKey& writer) const {
  if (prefixes_) return genuine(claimed, writer);
  return names_.announced_now(writer, participant_name_for(claimed));
}

void ParticipantCore::factory_delete() {
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  participant_ = nullptr;
}

ParticipantCore::~ParticipantCore() {
  // Endpoints hold a shared_ptr to us, so they are gone; topics released by them are
  // deleted already. delete_contained_entities is the safety net for anything left.
  if (participant_->delete_contained_entities() != ReturnCode::RETCODE_OK) {
    spdlog::warn("dds: participant '{}': could not delete contained entities", name_);
  }
  if (fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_) !=
      ReturnCode::RETCODE_OK) {
    spdlog::warn("dds: participant '{}' could not be deleted", name_);
  }
}

fdds::Topic& ParticipantCore::acquire_topic(const std::string& topic_name,
                                            std::unique_ptr<fdds::TopicDataType> type) {
  const std::string type_name = type->getName();
  std::lock_guard lock(topics_mutex_);
  if (auto it = topics_.find(topic_name); it != topics_.end()) {
    if (it->second.topic->get_type_name() != type_name) {
      throw DdsError("topic " + topic_name + " already carries type " + it->second.topic->get_type_name() +
                     ", not " + type_name);
    }
    ++it->second.users;
    return *it->second.topic;
  }
  // Register a type only once: registering a second TypeSupport instance under the
  // same name is rejected by Fast DDS even though the types are identical.
  if (participant_->find_type(type_name).empty()) {
    fdds::TypeSupport support(type.release());
    if (support.register_type(participant_) != ReturnCode::RETCODE_OK) {
      throw DdsError("could not register type " + type_name);
    }
  }
  fdds::Topic* created = participant_->create_topic(topic_name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (created == nullptr) {
    throw DdsError("could not create topic " + topic_name + " (type " + type_name + ")");
  }
  topics_.emplace(topic_name, TopicEntry{created, 1});
  return *created;
}

void ParticipantCore::release_topic(const std::string& topic_name) {
  std::lock_guard lock(topics_mutex_);
  auto it = topics_.find(topic_name);
  if (it == topics_.end()) return;
  if (--it->second.users == 0) {
    if (participant_->delete_topic(it->second.topic) != ReturnCode::RETCODE_OK) {
      spdlog::warn("dds: could not delete topic {}", topic_name);
    }
    topics_.erase(it);
  }
}

}  // namespace detail

Participant::Participant(const ParticipantOptions& options)
    : core_(std::make_shared<detail::ParticipantCore>(resolve_profile_file(options.profile_file),
                                                      resolve_domain_id(options.domain_id), options.name,
                                                      options.security)) {}

Participant::~Participant() = default;

std::uint32_t Participant::domain_id() const { return core_->domain_id(); }
const std::filesystem::path& Participant::profile_file() const { return core_->profile_file(); }
const std::string& Participant::name() const { return core_->name(); }
bool Participant::secured() const { return core_->secured(); }
fdds::DomainParticipant& Participant::native() const { return core_->participant(); }

}  // namespace covernet::dds
