// A fuzz target with a planted bug, to show that fuzz_mutate_* can fail: it
// aborts on any input holding "1e400" (one of InputMutator's hostile values).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  if (input.find("1e400") != std::string_view::npos) std::abort();
  return 0;
}
