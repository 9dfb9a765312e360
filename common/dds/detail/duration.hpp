#pragma once
// Internal: std::chrono to Fast DDS Duration_t, saturating instead of overflowing the
// 32-bit seconds field for "forever"-style timeouts.

#include <chrono>
#include <cstdint>
#include <limits>

#include <fastdds/rtps/common/Time_t.h>

namespace covernet::dds::detail {

inline eprosima::fastrtps::Duration_t to_duration(std::chrono::nanoseconds d) {
  if (d <= std::chrono::nanoseconds::zero()) return eprosima::fastrtps::Duration_t(0, 0);
  const auto secs = std::chrono::duration_cast<std::chrono::seconds>(d);
  if (secs.count() >= std::numeric_limits<std::int32_t>::max()) return eprosima::fastrtps::c_TimeInfinite;
  const auto ns = (d - secs).count();
  return eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(secs.count()),
                                        static_cast<std::uint32_t>(ns));
}

}  // namespace covernet::dds::detail
