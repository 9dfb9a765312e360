#pragma once
// The QoS of every covernet endpoint, in one place. Fast DDS defaults differ between
// writer and reader (reliable vs best effort) and several lose data silently (KEEP_LAST 1,
// 10 instances, 400 samples per instance), so each traffic class sets both sides
// explicitly and endpoints never use defaults.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace covernet::dds {

/// A named pair of matching writer and reader QoS for one traffic class.
struct QosProfile {
  std::string_view name;
  eprosima::fastdds::dds::DataWriterQos writer;
  eprosima::fastdds::dds::DataReaderQos reader;
};

namespace qos {
/// Samples a reliable_stream writer keeps: what a late-joining (restarted) reader is
/// replayed, and how far a matched reader may fall behind before the oldest samples are
/// gone for it. The writer never waits for acknowledgements: the reader of a killed
/// process stays matched until its DDS lease ends and acknowledges nothing, and a
/// KEEP_ALL writer would block (then fail) on it. Lockstep receivers only ever need
/// the newest step's samples.
inline constexpr std::int32_t kStreamWriterDepth = 5000;
/// Untaken samples a reliable_stream reader buffers before it stops acknowledging
/// (then writers retransmit later: slower, never lost). Memory is used only when needed.
inline constexpr std::int32_t kStreamReaderDepth = 100000;
/// How long write() may block (KEEP_ALL writers only; reliable_stream writers do not) before it throws.
inline constexpr std::int32_t kMaxBlockingSeconds = 5;
/// Writer heartbeat: see heartbeat.hpp (heartbeat_period()).
}  // namespace qos

/// Data that must arrive exactly once and in order (bundles, acks, reports, barrier
/// messages): RELIABLE, TRANSIENT_LOCAL, writer KEEP_LAST kStreamWriterDepth (never
/// blocks), reader KEEP_ALL, data sharing off.
/// A reader that matches late (or restarts) is replayed the writer's newest
/// kStreamWriterDepth samples, so receivers must tolerate seeing a sample again.
const QosProfile& reliable_stream();

/// Latest-value status (telemetry, MSCR/coverage/link status): RELIABLE, KEEP_LAST 1,
/// TRANSIENT_LOCAL so a late joiner gets the current value; older values may be skipped.
const QosProfile& state();

class Participant;

/// Default writer/reader profile names in deploy/fastdds/*.xml; they mirror reliable_stream().
inline constexpr const char* kXmlWriterProfile = "covernet_writer";
inline constexpr const char* kXmlReaderProfile = "covernet_reader";

/// Where the XML defaults loaded by `participant` disagree with reliable_stream(), one
/// line per field; empty if they agree. The XML copy exists only for programs that are
/// not covernet, so this keeps it from drifting silently.
std::vector<std::string> xml_default_mismatches(const Participant& participant);

}  // namespace covernet::dds
