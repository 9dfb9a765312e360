#pragma once
// The little XML the governance and permissions documents need beyond
// core::xml_escape: the shared <domains> element, and reading one element's
// text back.

#include <optional>
#include <string>
#include <string_view>

#include "security/domain_range.hpp"

namespace covernet::security {

// <domains><id_range><min>..</min><max>..</max></id_range></domains>, each line indented.
std::string domains_xml(const DomainRange& range, const std::string& indent);

// The text of the first <tag>...</tag> in `xml` (unescaped), if any.
std::optional<std::string> element_text(std::string_view xml, std::string_view tag);

}  // namespace covernet::security
