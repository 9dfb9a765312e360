#include "dds/mscr_status_publisher.hpp"

#include "covernet.h"
#include "dds/topic_names.hpp"

namespace covernet::dds {

MscrStatusPublisher::MscrStatusPublisher(const Participant& participant)
    : writer_(participant, topic::mscr_status) {}

void MscrStatusPublisher::publish(const core::MscrRow& row, const core::AgentCounters& counters) {
  msg::MscrStatus s;
  s.sim_time(row.t);
  s.mscr(row.mscr);
  s.level_ratios(row.ratios);
  s.delivered(row.delivered);
  s.duplicates_dropped(counters.duplicates_dropped);
  writer_.write(s);
}

}  // namespace covernet::dds
