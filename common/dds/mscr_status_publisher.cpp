#include "dds/mscr_status_publisher.hpp"

#include "covernet.h"
#include "dds/qos.hpp"
#include "dds/topic_names.hpp"
#include "dds/typed_writer.hpp"

namespace covernet::dds {

struct MscrStatusPublisher::Writer {
  explicit Writer(const Participant& p) : w(p, topic::mscr_status, state()) {}
  dds::Writer<msg::MscrStatus> w;
};

MscrStatusPublisher::MscrStatusPublisher(const Participant& participant)
    : writer_(std::make_unique<Writer>(participant)) {}

MscrStatusPublisher::~MscrStatusPublisher() = default;

void MscrStatusPublisher::publish(const core::MscrRow& row, const core::AgentCounters& counters) {
  msg::MscrStatus s;
  s.sim_time(row.t);
  s.mscr(row.mscr);
  s.level_ratios(row.ratios);
  s.delivered(row.delivered);
  s.duplicates_dropped(counters.duplicates_dropped);
  writer_->w.write(s);
}

}  // namespace covernet::dds
