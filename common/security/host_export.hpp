#pragma once
// The key material one host needs, copied out of a key-material folder
// (docs/security.md, "Provisioning keys per host"): both CA certificates,
// the signed governance, the manifest and the folders of the host's own
// processes; never a CA's private key.

#include <filesystem>
#include <string>
#include <vector>

namespace covernet::security {

// Checks each process's files in `dir` (check_process_files), then writes
// `out` (new or empty, as init's folder) with what a host running
// `process_ids` needs, private keys 0600. Returns the files written, relative
// to `out`. Throws KeyMaterialInputError for a bad `out` or a faulty process
// (the message names it), SecurityError for a failure while writing.
std::vector<std::filesystem::path> export_host_folder(const std::filesystem::path& dir,
                                                      const std::filesystem::path& out,
                                                      const std::vector<std::string>& process_ids);

}  // namespace covernet::security
