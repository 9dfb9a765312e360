#pragma once
// `covernet run --secure DIR`: the check of every process's key material in
// DIR (each agent the launcher starts, and its clock) before anything starts,
// so a bad file is named instead of a bare Fast DDS initialisation error later.

#include <filesystem>
#include <string>
#include <vector>

namespace covernet::cli {

// Empty if every process's files in `dir` pass security::check_process_files,
// else what is wrong with the first that does not.
std::string security_fault(const std::filesystem::path& dir, const std::vector<std::string>& process_ids);

}  // namespace covernet::cli
