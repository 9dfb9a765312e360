#pragma once
// Server-sent-events framing (WHATWG HTML, "event stream"): one message per
// frame, each line of the payload on its own `data:` line, blank line last.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace covernet::core {

// `event` empty: an unnamed message (the page's onmessage). `id` sets the
// stream's last event id.
std::string sse_frame(std::string_view data, std::string_view event = {},
                      std::optional<std::uint64_t> id = std::nullopt);
// A comment line: keeps the connection alive and lets the server notice a
// client that went away.
std::string sse_comment(std::string_view text);
// Tells the browser how long to wait before reconnecting.
std::string sse_retry(std::uint32_t milliseconds);

}  // namespace covernet::core
