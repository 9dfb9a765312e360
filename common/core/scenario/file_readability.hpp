#pragma once
// Why a file given by the user cannot be read, in the words every command
// prints: "cannot read FILE: permission denied" (or the errno's own text).

#include <filesystem>
#include <string>

namespace covernet::core {

// "" if path opens for reading and is not a directory; otherwise
// "cannot read PATH: REASON", REASON being the open error's text in lower
// case ("permission denied", "no such file or directory") or "it is a directory".
std::string unreadable_file_reason(const std::filesystem::path& path);

// Throws std::runtime_error(unreadable_file_reason(path)) if that is not "".
void require_readable_file(const std::filesystem::path& path);

}  // namespace covernet::core
