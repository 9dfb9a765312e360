#pragma once
// The CLI11 check for every file argument: the file must open for reading, or
// the command stops with "cannot read FILE: permission denied" (exit 2).

#include <CLI/CLI.hpp>

#include <string>

#include "core/scenario/file_readability.hpp"

namespace covernet::cli {

inline CLI::Validator readable_file() {
  return CLI::Validator([](std::string& path) { return core::unreadable_file_reason(path); }, "FILE");
}

}  // namespace covernet::cli
