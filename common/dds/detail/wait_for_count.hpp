#pragma once
// Internal: block on an entity's StatusCondition until a counter (e.g. matched
// endpoints) reaches a target. A WaitSet instead of a listener: listeners run under
// the entity's lock, which makes deleting entities from other threads deadlock-prone.

#include <chrono>
#include <cstddef>

#include <fastdds/dds/core/Entity.hpp>
#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/core/status/StatusMask.hpp>

#include "dds/detail/duration.hpp"

namespace covernet::dds::detail {

/// `current()` must read the status (which also resets its trigger), so a change that
/// lands between the read and the wait still wakes the wait.
template <class Current>
bool wait_for_count(eprosima::fastdds::dds::Entity& entity, const eprosima::fastdds::dds::StatusMask& mask,
                    std::size_t target, std::chrono::nanoseconds timeout, Current current) {
  using clock = std::chrono::steady_clock;
  const auto deadline = clock::now() + timeout;
  auto& condition = entity.get_statuscondition();
  condition.set_enabled_statuses(mask);
  eprosima::fastdds::dds::WaitSet waitset;
  waitset.attach_condition(condition);
  eprosima::fastdds::dds::ConditionSeq active;
  for (;;) {
    if (current() >= target) return true;
    const auto now = clock::now();
    if (now >= deadline) return false;
    waitset.wait(active, to_duration(deadline - now));
  }
}

}  // namespace covernet::dds::detail
