// --domain-range: what a deployment's governance and grants cover.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "security/domain_range.hpp"
#include "security/security_error.hpp"

namespace covernet::security {
namespace {

std::string refusal(const std::string& text) {
  try {
    parse_domain_range(text);
  } catch (const SecurityError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(DomainRange, ReadsARangeOrOneId) {
  const DomainRange r = parse_domain_range("4-17");
  EXPECT_EQ(r.min, 4);
  EXPECT_EQ(r.max, 17);
  const DomainRange one = parse_domain_range("232");
  EXPECT_EQ(one.min, 232);
  EXPECT_EQ(one.max, 232);
  EXPECT_EQ(to_string(parse_domain_range("0-232")), "0-232");
}

TEST(DomainRange, RefusesWhatIsNoDomainRange) {
  EXPECT_THAT(refusal("0-233"), ::testing::HasSubstr("'233' is no domain id (0 to 232)"));
  EXPECT_THAT(refusal("9-3"), ::testing::HasSubstr("the first id must not exceed the last"));
  EXPECT_THAT(refusal("a-3"), ::testing::HasSubstr("'a' is no domain id"));
  EXPECT_THAT(refusal(""), ::testing::HasSubstr("is no domain id"));
  EXPECT_THAT(refusal("3-"), ::testing::HasSubstr("'' is no domain id"));
}

}  // namespace
}  // namespace covernet::security
