#include "dds/qos.hpp"

#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include "dds/detail/participant_core.hpp"
#include "dds/heartbeat.hpp"
#include "dds/participant.hpp"

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;

namespace covernet::dds {

namespace {

// Settings both traffic classes share.
template <class Qos>
void common_endpoint(Qos& q) {
  q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  q.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  // Fast DDS enables data sharing by itself for fixed-size types; such samples bypass
  // the transport and can overtake samples of other topics, breaking cross-topic order.
  q.data_sharing().off();
  // Our types have unbounded strings/sequences: size payloads to the actual sample and
  // reuse them instead of preallocating the (large) worst-case size for every slot.
  q.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
}

void history(fdds::HistoryQosPolicy& h, fdds::ResourceLimitsQosPolicy& r, bool keep_all, std::int32_t depth) {
  h.kind = keep_all ? fdds::KEEP_ALL_HISTORY_QOS : fdds::KEEP_LAST_HISTORY_QOS;
  h.depth = keep_all ? 1 : depth;  // depth is ignored for KEEP_ALL
  // All covernet types are unkeyed (one instance). The default max_instances (10) and
  // max_samples_per_instance (400) would cap KEEP_ALL at 400 samples.
  r.max_instances = 1;
  r.max_samples_per_instance = depth;
  r.max_samples = depth;
  r.allocated_samples = depth < 100 ? depth : 100;
  r.extra_samples = 1;
}

fdds::DataWriterQos writer(bool keep_all, std::int32_t depth) {
  fdds::DataWriterQos q;
  common_endpoint(q);
  history(q.history(), q.resource_limits(), keep_all, depth);
  q.reliability().max_blocking_time = Duration_t(qos::kMaxBlockingSeconds, 0);
  q.publish_mode().kind = fdds::SYNCHRONOUS_PUBLISH_MODE;
  // The default 3 s heartbeat makes repairs and wait_for_acknowledgments slow.
  const auto hb = heartbeat_period();
  q.reliable_writer_qos().times.heartbeatPeriod =
      Duration_t(static_cast<std::int32_t>(hb.count() / 1000),
                 static_cast<std::uint32_t>(hb.count() % 1000) * 1'000'000u);
  return q;
}

fdds::DataReaderQos reader(bool keep_all, std::int32_t depth) {
  fdds::DataReaderQos q;
  common_endpoint(q);
  history(q.history(), q.resource_limits(), keep_all, depth);
  // Answer heartbeats at once: the default 5 ms delay is added to every acknowledgement
  // round trip (wait_for_acknowledgments, freeing writer history).
  q.reliable_reader_qos().times.heartbeatResponseDelay = Duration_t(0, 0);
  return q;
}

}  // namespace

const QosProfile& reliable_stream() {
  static const QosProfile profile{"reliable_stream", writer(false, qos::kStreamWriterDepth),
                                  reader(true, qos::kStreamReaderDepth)};
  return profile;
}

const QosProfile& state() {
  static const QosProfile profile{"state", writer(false, 1), reader(false, 1)};
  return profile;
}

namespace {

template <class Qos>
void compare_common(const Qos& xml, const Qos& code, const std::string& side, std::vector<std::string>& out) {
  const auto check = [&](bool same, const char* field) {
    if (!same) out.push_back(side + ": " + field + " differs from reliable_stream()");
  };
  check(xml.reliability().kind == code.reliability().kind, "reliability.kind");
  check(xml.durability().kind == code.durability().kind, "durability.kind");
  check(xml.history().kind == code.history().kind, "history.kind");
  check(xml.resource_limits().max_samples == code.resource_limits().max_samples,
        "resource_limits.max_samples");
  check(xml.resource_limits().max_instances == code.resource_limits().max_instances,
        "resource_limits.max_instances");
  check(xml.resource_limits().max_samples_per_instance == code.resource_limits().max_samples_per_instance,
        "resource_limits.max_samples_per_instance");
  check(xml.data_sharing().kind() == code.data_sharing().kind(), "data_sharing.kind");
  check(xml.endpoint().history_memory_policy == code.endpoint().history_memory_policy,
        "endpoint.history_memory_policy");
}

}  // namespace

std::vector<std::string> xml_default_mismatches(const Participant& participant) {
  std::vector<std::string> out;
  const auto& core = participant.core();
  const QosProfile& code = reliable_stream();
  fdds::DataWriterQos w;
  if (core->publisher().get_datawriter_qos_from_profile(kXmlWriterProfile, w) !=
      eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    out.push_back(std::string("writer: profile ") + kXmlWriterProfile + " missing");
  } else {
    compare_common(w, code.writer, "writer", out);
    if (!(w.reliability().max_blocking_time == code.writer.reliability().max_blocking_time)) {
      out.emplace_back("writer: reliability.max_blocking_time differs from reliable_stream()");
    }
    if (w.publish_mode().kind != code.writer.publish_mode().kind) {
      out.emplace_back("writer: publish_mode.kind differs from reliable_stream()");
    }
    if (!(w.reliable_writer_qos().times.heartbeatPeriod ==
          code.writer.reliable_writer_qos().times.heartbeatPeriod)) {
      out.emplace_back("writer: times.heartbeatPeriod differs from reliable_stream()");
    }
  }
  fdds::DataReaderQos r;
  if (core->subscriber().get_datareader_qos_from_profile(kXmlReaderProfile, r) !=
      eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    out.push_back(std::string("reader: profile ") + kXmlReaderProfile + " missing");
  } else {
    compare_common(r, code.reader, "reader", out);
    if (!(r.reliable_reader_qos().times.heartbeatResponseDelay ==
          code.reader.reliable_reader_qos().times.heartbeatResponseDelay)) {
      out.emplace_back("reader: times.heartbeatResponseDelay differs from reliable_stream()");
    }
  }
  return out;
}

}  // namespace covernet::dds
