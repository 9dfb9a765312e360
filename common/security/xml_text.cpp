#include "security/xml_text.hpp"

namespace covernet::security {

std::string domains_xml(const DomainRange& range, const std::string& indent) {
  return indent + "<domains>\n" + indent + "  <id_range>\n" + indent + "    <min>" +
         std::to_string(range.min) + "</min>\n" + indent + "    <max>" + std::to_string(range.max) +
         "</max>\n" + indent + "  </id_range>\n" + indent + "</domains>\n";
}

namespace {
std::string unescaped(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    bool replaced = false;
    for (const auto& [entity, c] :
         {std::pair<std::string_view, char>{"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}}) {
      if (text.substr(i, entity.size()) == entity) {
        out += c;
        i += entity.size() - 1;
        replaced = true;
        break;
      }
    }
    if (!replaced) out += text[i];
  }
  return out;
}
}  // namespace

std::optional<std::string> element_text(std::string_view xml, std::string_view tag) {
  const std::string open = "<" + std::string(tag) + ">";
  const std::string close = "</" + std::string(tag) + ">";
  const std::size_t begin = xml.find(open);
  if (begin == std::string_view::npos) return std::nullopt;
  const std::size_t content = begin + open.size();
  const std::size_t end = xml.find(close, content);
  if (end == std::string_view::npos) return std::nullopt;
  return unescaped(xml.substr(content, end - content));
}

}  // namespace covernet::security
