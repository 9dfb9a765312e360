#pragma once
// `covernet run --secure DIR`: which processes of a run load key material from
// DIR (every agent the launcher starts, its clock, and the Discovery Server
// where one runs), and the check of all of them before anything starts, so a
// bad file is named instead of a bare Fast DDS initialisation error later.

#include <filesystem>
#include <string>
#include <vector>

namespace covernet::cli {

// Empty if every process's files in `dir` pass security::check_process_files,
// else what is wrong with the first that does not.
std::string security_fault(const std::filesystem::path& dir, const std::vector<std::string>& process_ids);

// The identity certificate of `process_id` in `dir`.
std::filesystem::path certificate_of(const std::filesystem::path& dir, const std::string& process_id);

// The <propertiesPolicy> that loads DDS Security's builtin plugins with the
// files of `process_id` in `dir` (for a Discovery Server's XML profile).
std::string security_properties_xml(const std::filesystem::path& dir, const std::string& process_id);

}  // namespace covernet::cli
