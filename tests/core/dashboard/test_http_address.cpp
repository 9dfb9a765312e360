// --http ADDR:PORT parsing.
#include <gtest/gtest.h>

#include "core/dashboard/http_address.hpp"

using covernet::core::parse_http_address;

TEST(HttpAddress, ParsesHostAndPort) {
  const auto a = parse_http_address("127.0.0.1:8470");
  EXPECT_EQ(a.host, "127.0.0.1");
  EXPECT_EQ(a.port, 8470);
  EXPECT_EQ(a.url(), "http://127.0.0.1:8470/");
  EXPECT_EQ(parse_http_address("0.0.0.0:0").port, 0);
  EXPECT_EQ(parse_http_address("[::1]:80").host, "::1");
  EXPECT_EQ(parse_http_address("[::1]:80").url(), "http://[::1]:80/");
}

TEST(HttpAddress, RejectsWhatIsNotAddrPort) {
  for (const char* bad : {"8470", ":8470", "localhost:", "localhost:http", "localhost:65536", "h:123456"}) {
    EXPECT_THROW(parse_http_address(bad), std::invalid_argument) << bad;
  }
}

// Why #5: `run --http 999.1.1.1:80` started 7 processes before failing.
TEST(HttpAddress, RejectsANumericHostThatIsNoAddress) {
  for (const char* bad : {"999.1.1.1:80", "1.2.3:80", "[::g]:80"}) {
    EXPECT_THROW(parse_http_address(bad), std::invalid_argument) << bad;
  }
  EXPECT_EQ(parse_http_address("0.0.0.0:80").host, "0.0.0.0");
}
