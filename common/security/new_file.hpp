#pragma once
// Writing a file of key material: all or nothing, never over an existing file,
// and a private key never readable by anybody else, not even for an instant.

#include <filesystem>
#include <string_view>

namespace covernet::security {

enum class FileAccess {
  owner_only,      // 0600: private keys
  world_readable,  // 0644: certificates and documents
};

// Writes `content` to `path`, which must not exist yet: into a temporary file
// beside it, created with O_CREAT|O_EXCL and its final mode (so it is never
// chmod-ed), synced, then linked to `path` (refused if something appeared
// there meanwhile). A reader sees the whole file or none. Throws SecurityError.
void write_new_file(const std::filesystem::path& path, std::string_view content, FileAccess access);

}  // namespace covernet::security
