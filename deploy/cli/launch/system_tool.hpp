#pragma once
// Runs a system tool (ip, nft) to completion, feeding it `input` on stdin and
// collecting its stdout and stderr, without a shell.

#include <string>
#include <vector>

namespace covernet::cli {

struct ToolResult {
  int status = -1;  // the exit code, or -1 if it could not run or was killed
  std::string output;
  bool ok() const { return status == 0; }
};

// `argv[0]` is looked up in /usr/sbin, /sbin, /usr/bin, /bin unless it has a slash.
ToolResult run_tool(const std::vector<std::string>& argv, const std::string& input = {});
// The full path of a tool in those directories, or "" if it is not there.
std::string find_tool(const std::string& name);

}  // namespace covernet::cli
