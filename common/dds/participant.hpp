#pragma once
// A covernet DDS participant, created from our XML profile so that every process
// uses the same transports (localhost only by default). Writers and readers keep the
// underlying participant alive, so handles may be destroyed in any order.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace eprosima::fastdds::dds {
class DomainParticipant;
}

namespace covernet::dds {

namespace detail {
class ParticipantCore;
}

/// Environment variable naming the XML profile file; overrides the default path.
inline constexpr const char* kProfileEnv = "COVERNET_FASTDDS_PROFILE";
/// Environment variable holding the DDS domain id (0..232).
inline constexpr const char* kDomainEnv = "COVERNET_DOMAIN";
/// Set by the launcher for a restarted process (see cli::ProcessGroup).
inline constexpr const char* kParticipantIdEnv = "COVERNET_PARTICIPANT_ID";
/// Name of the participant profile every covernet profile file must define.
inline constexpr const char* kParticipantProfile = "covernet_participant";
/// Environment variable naming a key-material folder (`covernet security init`):
/// set, every covernet participant joins with DDS Security (docs/security.md).
inline constexpr const char* kSecurityDirEnv = "COVERNET_SECURITY_DIR";
/// Largest domain id for which the RTPS port formula stays below 65535.
inline constexpr std::uint32_t kMaxDomainId = 232;

/// <dir of /proc/self/exe>/../share/covernet/fastdds/covernet-localhost.xml, i.e. the
/// profile installed (or copied into the build tree) next to our binaries.
std::filesystem::path default_profile_file();

/// The profile to load: `explicit_path` if given, else $COVERNET_FASTDDS_PROFILE if set,
/// else default_profile_file(). Throws ConfigError naming the path if it does not exist.
std::filesystem::path resolve_profile_file(
    const std::optional<std::filesystem::path>& explicit_path = std::nullopt);

/// The domain id to join: `explicit_id` if given, else $COVERNET_DOMAIN if set, else 0.
/// Throws ConfigError if the value is not an integer in [0, kMaxDomainId].
std::uint32_t resolve_domain_id(std::optional<std::uint32_t> explicit_id = std::nullopt);

/// The RTPS participant id to take: $COVERNET_PARTICIPANT_ID if set, else
/// nullopt (Fast DDS picks the lowest free one). Throws ConfigError if the
/// value is not an integer in [0, 119] (the ids the localhost profile's
/// discovery reaches).
std::optional<std::uint32_t> resolve_participant_id();

/// The participant name of covernet process `process_id` ("covernet-sn0",
/// "covernet-clock"): in plain mode a sample claiming sender X is genuine only
/// from a participant of this name (SenderCheck).
std::string participant_name_for(const std::string& process_id);

/// Who a secured participant is: the key-material folder and the process id
/// whose certificate, key and permissions it loads (DIR/<process_id>/).
struct SecurityIdentity {
  std::filesystem::path dir;
  std::string process_id;
};

/// The identity of `process_id` in $COVERNET_SECURITY_DIR, or nullopt when it is
/// unset or empty (plain mode).
std::optional<SecurityIdentity> security_from_env(const std::string& process_id);

struct ParticipantOptions {
  std::optional<std::filesystem::path> profile_file{};  ///< see resolve_profile_file
  std::optional<std::uint32_t> domain_id{};             ///< see resolve_domain_id
  std::string name = "covernet";                        ///< shown by discovery tools
  /// Set: DDS Security's builtin plugins (PKI-DH, Access-Permissions,
  /// AES-GCM-GMAC) with this identity's files, checked first (ConfigError).
  std::optional<SecurityIdentity> security{};
};

/// Owns one DomainParticipant plus the publisher/subscriber our endpoints hang off.
class Participant {
 public:
  /// Loads the profile (once per file per process) and joins the domain.
  /// Throws ConfigError for profile/domain problems, DdsError if Fast DDS refuses.
  explicit Participant(const ParticipantOptions& options = {});
  ~Participant();

  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;
  Participant(Participant&&) noexcept = default;
  Participant& operator=(Participant&&) noexcept = default;

  std::uint32_t domain_id() const;
  const std::filesystem::path& profile_file() const;
  const std::string& name() const;
  /// True when joined with DDS Security.
  bool secured() const;

  /// Escape hatch for code inside common/dds that needs an entity we do not wrap.
  eprosima::fastdds::dds::DomainParticipant& native() const;

  /// Shared with endpoints so the participant outlives them (internal use).
  const std::shared_ptr<detail::ParticipantCore>& core() const { return core_; }

 private:
  std::shared_ptr<detail::ParticipantCore> core_;
};

}  // namespace covernet::dds
