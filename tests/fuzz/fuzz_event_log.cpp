// libFuzzer target: any bytes as a run's dashboard/events.jsonl, read the way
// `covernet replay` reads it. Bad input must be a std::runtime_error naming
// the file and line (a torn last line is skipped and reported).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "core/dashboard/event_log.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/covernet-fuzz-events-" + std::to_string(getpid()) + ".jsonl";
  FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    std::size_t torn = 0;
    const auto events = covernet::core::read_event_log(path, &torn);
    for (const auto& e : events) (void)covernet::core::to_json_line(e);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
