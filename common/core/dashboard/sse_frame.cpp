#include "core/dashboard/sse_frame.hpp"

namespace covernet::core {

namespace {
// CR, LF and CRLF all end a line in an event stream.
void append_lines(std::string& out, std::string_view field, std::string_view text) {
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == '\n' || text[i] == '\r') {
      out.append(field).append(": ").append(text.substr(start, i - start)).append("\n");
      if (i + 1 < text.size() && text[i] == '\r' && text[i + 1] == '\n') ++i;
      start = i + 1;
    }
  }
}

std::string one_line(std::string_view text) {
  std::string s(text);
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}
}  // namespace

std::string sse_frame(std::string_view data, std::string_view event, std::optional<std::uint64_t> id) {
  std::string out;
  if (!event.empty()) out.append("event: ").append(one_line(event)).append("\n");
  if (id) out.append("id: ").append(std::to_string(*id)).append("\n");
  append_lines(out, "data", data);
  out.append("\n");
  return out;
}

std::string sse_comment(std::string_view text) {
  std::string out;
  append_lines(out, "", text);  // ": text" lines
  out.append("\n");
  return out;
}

std::string sse_retry(std::uint32_t milliseconds) {
  return "retry: " + std::to_string(milliseconds) + "\n\n";
}

}  // namespace covernet::core
