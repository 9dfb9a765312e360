#include "core/io/xml_escape.hpp"

#include <gtest/gtest.h>

#include <string>

using covernet::core::xml_escape;

TEST(XmlEscape, ReplacesMarkupByEntities) {
  EXPECT_EQ(xml_escape("a<b & \"c\" > 'd'"), "a&lt;b &amp; &quot;c&quot; &gt; &apos;d&apos;");
  EXPECT_EQ(xml_escape("CN=sn1,O=covernet"), "CN=sn1,O=covernet");
}

// XML 1.0 has no way to write them, escaped or not: one would invalidate the file.
TEST(XmlEscape, ReplacesForbiddenControlCharactersKeepsWhitespace) {
  EXPECT_EQ(xml_escape(std::string("a\0b\x1f", 4)),
            "a\xEF\xBF\xBD"
            "b\xEF\xBF\xBD");
  EXPECT_EQ(xml_escape("tab\tcr\rlf\n"), "tab\tcr\rlf\n");
}
