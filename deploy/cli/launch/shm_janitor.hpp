#pragma once
// Removes Fast DDS shared-memory files that a killed participant left in
// /dev/shm. `fastdds shm clean` misses port files whose lock file a peer
// already removed (seen on Fast DDS 2.9), so a file counts as orphaned when no
// live process has it mapped or open.

#include <cstddef>
#include <string>

namespace covernet::cli {

// Returns how many files were removed. `dir` is /dev/shm except in tests.
std::size_t remove_orphaned_fastdds_shm(const std::string& dir = "/dev/shm");

}  // namespace covernet::cli
