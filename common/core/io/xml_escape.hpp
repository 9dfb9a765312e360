#pragma once
// Text as it may appear in an XML file (SVG plots, DDS Security documents).

#include <string>
#include <string_view>

namespace covernet::core {

// Text with &, <, >, " and ' replaced by XML entities, and every control
// character XML 1.0 forbids (all below 0x20 but tab, CR, LF) by U+FFFD.
std::string xml_escape(std::string_view text);

}  // namespace covernet::core
