#include "dds/transport_loss.hpp"

#include <gtest/gtest.h>

#include "dds/error.hpp"

namespace covernet::dds {
namespace {

TEST(TransportLoss, ParsesWhatItFormats) {
  const TransportLoss loss{{1, 0.3}, {7, 0.05}};
  EXPECT_EQ(format_transport_loss(loss), "1:0.3,7:0.05");
  EXPECT_EQ(parse_transport_loss("1:0.3,7:0.05"), loss);
}

TEST(TransportLoss, RejectsMalformedText) {
  for (const char* bad : {"", "1", "1:", ":0.3", "1:1", "1:-0.1", "1:0.3,1:0.2", "120:0.1", "x:0.1",
                          "1:0.3x", "-1:0.2", "1:0.3,"}) {
    EXPECT_THROW(parse_transport_loss(bad), ConfigError) << bad;
  }
}

TEST(TransportLoss, UnicastPortsFollowTheRtpsFormula) {
  EXPECT_EQ(unicast_ports(0, 0), (std::pair<std::uint16_t, std::uint16_t>{7410, 7411}));
  EXPECT_EQ(unicast_ports(3, 2), (std::pair<std::uint16_t, std::uint16_t>{8164, 8165}));
}

}  // namespace
}  // namespace covernet::dds
