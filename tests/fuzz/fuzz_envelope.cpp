// libFuzzer target: any bytes as a sample read from the bus. The first byte
// picks the topic's type; the rest is its CDR payload, decoded as the agents
// and the launcher decode it (from_cdr_bytes, then from_idl). A malformed
// sample must be a DdsError or an error from from_idl, never a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "covernet.h"
#include "dds/cdr_bytes.hpp"
#include "dds/envelope_conversion.hpp"

namespace {

template <class T, class Use>
void decode(const std::string& bytes, const Use& use) {
  try {
    use(covernet::dds::from_cdr_bytes<T>(bytes));
  } catch (const covernet::dds::DdsError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace covernet;
  if (size == 0) return 0;
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 6) {
    case 0:
      decode<msg::Envelope>(bytes, [](const msg::Envelope& e) {
        std::string error;
        if (const auto env = dds::from_idl(e, error)) {
          // What was accepted must survive the way back onto the bus.
          std::string again;
          if (!dds::from_idl(dds::to_idl(*env, 0), again)) __builtin_trap();
        }
      });
      break;
    case 1:
      decode<msg::StepDone>(bytes, [](const msg::StepDone& d) { (void)dds::from_idl(d.counters()); });
      break;
    case 2:
      decode<msg::ClockTick>(bytes, [](const msg::ClockTick&) {});
      break;
    case 3:
      decode<msg::MscrStatus>(bytes, [](const msg::MscrStatus&) {});
      break;
    case 4:
      decode<msg::CoverageStatus>(bytes, [](const msg::CoverageStatus&) {});
      break;
    default:
      decode<msg::LinkStatus>(bytes, [](const msg::LinkStatus&) {});
      break;
  }
  return 0;
}
