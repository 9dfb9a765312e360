// EnvelopeWriters: each envelope goes out on its recipient's topic only, one
// writer per recipient, made on first use; the writers' readers are matched
// per link (what the swarm layout rests on).

#include "dds/envelope_writers.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "dds/envelope_conversion.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"
#include "dds/topic_names.hpp"
#include "dds/typed_reader.hpp"

namespace dds = covernet::dds;
namespace core = covernet::core;
namespace msg = covernet::msg;
using namespace std::chrono_literals;

namespace {

msg::Envelope ack(const std::string& to, std::uint64_t seq) {
  return dds::to_idl(core::Envelope{"gateway", to, seq, 1.0, core::CustodyAck{{{"sn0", seq}}}}, 2);
}

std::vector<std::uint64_t> take_seqs(dds::Reader<msg::Envelope>& reader, std::size_t n) {
  std::vector<std::uint64_t> seqs;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (seqs.size() < n && std::chrono::steady_clock::now() < deadline) {
    if (!reader.wait(20ms)) continue;
    for (const msg::Envelope& e : reader.take()) seqs.push_back(e.seq());
  }
  return seqs;
}

}  // namespace

TEST(EnvelopeWriters, EachEnvelopeReachesOnlyItsRecipientsTopic) {
  dds::Participant sender{{.name = "writers-sender"}};
  dds::Participant receiver{{.name = "writers-receiver"}};
  dds::Reader<msg::Envelope> gn0(receiver, dds::topic::envelope_to("gn0"), dds::reliable_stream());
  dds::Reader<msg::Envelope> gn1(receiver, dds::topic::envelope_to("gn1"), dds::reliable_stream());
  dds::EnvelopeWriters writers(sender, 5s);
  EXPECT_EQ(writers.links(), 0u);
  // Written before any reader matched: TRANSIENT_LOCAL hands them over on matching.
  writers.write(ack("gn0", 0));
  writers.write(ack("gn1", 1));
  writers.write(ack("gn0", 2));
  EXPECT_EQ(writers.links(), 2u);
  EXPECT_EQ(take_seqs(gn0, 2), (std::vector<std::uint64_t>{0, 2}));
  EXPECT_EQ(take_seqs(gn1, 1), (std::vector<std::uint64_t>{1}));
  EXPECT_TRUE(writers.wait_for_acknowledgments(10s));
  // Nothing else arrives: the gn1 writer is not matched with gn0's reader.
  EXPECT_FALSE(gn0.wait(100ms));
}

TEST(EnvelopeWriters, OpenMakesTheWritersBeforeTheFirstEnvelope) {
  dds::Participant sender{{.name = "writers-sender"}};
  dds::Participant receiver{{.name = "writers-receiver"}};
  dds::Reader<msg::Envelope> station(receiver, dds::topic::envelope_to("ground_station"),
                                     dds::reliable_stream());
  dds::EnvelopeWriters writers(sender, 5s);
  writers.open({"ground_station", "gn0"});
  EXPECT_EQ(writers.links(), 2u);
  EXPECT_TRUE(station.wait_for_matched(1, 20s));
  writers.write(ack("ground_station", 7));
  EXPECT_EQ(take_seqs(station, 1), (std::vector<std::uint64_t>{7}));
  EXPECT_EQ(writers.links(), 2u);
}

TEST(EnvelopeTopics, RecipientTopicsAreCovernetTopics) {
  EXPECT_EQ(dds::topic::envelope_to("sn12"), "covernet/envelope/sn12");
  EXPECT_TRUE(dds::topic::is_covernet_topic(dds::topic::envelope_to("gn0")));
}
