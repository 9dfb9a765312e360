#pragma once
// Internal: the GUID prefix bytes DDS Security's PKI-DH forces on a
// participant. Fast DDS 2.9 (PKIDH.cpp, adjust_participant_key) makes the
// first 6 bytes 0x80 | the first 47 bits of SHA-256 over the DER subject name
// of the participant's certificate, and checks them on every remote
// participant it authenticates; so the expected prefix of a process follows
// from its certificate subject alone.

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace covernet::dds::detail {

using AuthenticatedPrefix = std::array<std::uint8_t, 6>;

class SubjectPrefixes {
 public:
  /// `own_certificate`: a certificate of the deployment, whose subject is
  /// the template (same attributes and string types) for every process:
  /// its CN replaced by a process id gives that process's subject. Throws
  /// DdsError if it cannot be read or has no CN.
  explicit SubjectPrefixes(const std::filesystem::path& own_certificate);
  ~SubjectPrefixes();
  SubjectPrefixes(const SubjectPrefixes&) = delete;
  SubjectPrefixes& operator=(const SubjectPrefixes&) = delete;

  /// The prefix bytes of the participant whose certificate is CN=`process_id`.
  AuthenticatedPrefix of(const std::string& process_id) const;
  /// The same for the certificate itself (to check against our own GUID).
  const AuthenticatedPrefix& own() const { return own_; }

 private:
  struct Template;
  std::unique_ptr<Template> template_;
  AuthenticatedPrefix own_{};
  mutable std::mutex mutex_;
  mutable std::map<std::string, AuthenticatedPrefix> cache_;
};

}  // namespace covernet::dds::detail
