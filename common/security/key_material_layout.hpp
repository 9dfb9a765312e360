#pragma once
// Where each file of a key-material folder lives (docs/security.md, "Key
// material"): the one place that names them, for `security init` that writes
// them and the checks that read them.

#include <filesystem>
#include <string_view>

#include "security/process_files.hpp"

namespace covernet::security::layout {

std::filesystem::path manifest(const std::filesystem::path& dir);
std::filesystem::path ca_folder(const std::filesystem::path& dir);
std::filesystem::path identity_ca_certificate(const std::filesystem::path& dir);
std::filesystem::path identity_ca_key(const std::filesystem::path& dir);
std::filesystem::path permissions_ca_certificate(const std::filesystem::path& dir);
std::filesystem::path permissions_ca_key(const std::filesystem::path& dir);
std::filesystem::path governance_xml(const std::filesystem::path& dir);
std::filesystem::path governance_signed(const std::filesystem::path& dir);
std::filesystem::path process_folder(const std::filesystem::path& dir, std::string_view process_id);
std::filesystem::path identity_certificate(const std::filesystem::path& dir, std::string_view process_id);
std::filesystem::path private_key(const std::filesystem::path& dir, std::string_view process_id);
std::filesystem::path permissions_xml(const std::filesystem::path& dir, std::string_view process_id);
std::filesystem::path permissions_signed(const std::filesystem::path& dir, std::string_view process_id);

// Every path of one process, absolute (as Fast DDS's file:// properties need them).
ProcessFiles process_files(const std::filesystem::path& dir, std::string_view process_id);

}  // namespace covernet::security::layout
