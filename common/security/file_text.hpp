#pragma once
// The whole content of a small file (a certificate, a key, a signed document).

#include <filesystem>
#include <string>

namespace covernet::security {

// Throws SecurityError naming `file` if it is missing, not a regular file or unreadable.
std::string read_file_text(const std::filesystem::path& file);

}  // namespace covernet::security
