// SenderCheck in plain mode: a sample's claimed sender is genuine only from
// the participant that announced that process's name (docs/security.md,
// "Threat model"); the writer of each taken sample is its participant's key.

#include "dds/sender_check.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <optional>
#include <vector>

#include "dds/participant.hpp"
#include "dds/participant_key.hpp"
#include "dds/qos.hpp"
#include "dds/topic_names.hpp"
#include "dds/typed_reader.hpp"
#include "dds/typed_writer.hpp"

namespace dds = covernet::dds;
namespace msg = covernet::msg;
using namespace std::chrono_literals;

namespace {

// Writes one probe sample from a participant named after `process`, and
// returns the writer's participant key as the reader saw it.
dds::ParticipantKey written_by(const dds::Participant& writer_participant,
                               dds::Reader<msg::Telemetry>& reader) {
  dds::Writer<msg::Telemetry> writer(writer_participant, dds::topic::probe, dds::reliable_stream());
  EXPECT_TRUE(writer.wait_for_matched(1, 20s));
  writer.write(msg::Telemetry{});
  std::vector<msg::Telemetry> samples;
  std::vector<dds::ParticipantKey> writers;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (samples.empty() && std::chrono::steady_clock::now() < deadline) {
    reader.wait(20ms);
    reader.take(samples, writers);
  }
  EXPECT_EQ(writers.size(), 1u);
  return writers.empty() ? dds::ParticipantKey{} : writers.front();
}

}  // namespace

TEST(SenderCheck, PlainModeBindsTheClaimToTheAnnouncedName) {
  dds::Participant receiver({.name = dds::participant_name_for("gateway")});
  dds::Reader<msg::Telemetry> reader(receiver, dds::topic::probe, dds::reliable_stream());
  dds::Participant gn0({.name = dds::participant_name_for("gn0")});
  dds::Participant rogue({.name = dds::participant_name_for("rogue")});
  const dds::SenderCheck check(receiver);
  const dds::ParticipantKey from_gn0 = written_by(gn0, reader);
  const dds::ParticipantKey from_rogue = written_by(rogue, reader);
  EXPECT_NE(from_gn0, from_rogue);
  EXPECT_TRUE(check.genuine("gn0", from_gn0));
  EXPECT_FALSE(check.genuine("gn0", from_rogue)) << "a rogue claiming gn0";
  EXPECT_FALSE(check.genuine("gateway", from_gn0)) << "gn0 claiming the gateway";
  EXPECT_TRUE(check.genuine("rogue", from_rogue));
  EXPECT_FALSE(check.genuine("gn0", dds::ParticipantKey{})) << "an unknown participant";
  EXPECT_EQ(check.genuine_now("gn0", from_gn0), std::optional<bool>(true));
  EXPECT_EQ(check.genuine_now("gn0", from_rogue), std::optional<bool>(false));
  EXPECT_EQ(check.genuine_now("gn0", dds::ParticipantKey{1}), std::nullopt)
      << "a participant discovery has not reported: undecided, no wait";
}
