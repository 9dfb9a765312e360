#include "dds/participant_key.hpp"

#include <cstdio>
#include <stdexcept>

namespace covernet::dds {

std::string to_string(const ParticipantKey& key) {
  std::string text;
  for (std::size_t i = 0; i < key.size(); ++i) {
    char byte[4];
    std::snprintf(byte, sizeof byte, "%02x", key[i]);
    if (i > 0) text += '.';
    text += byte;
  }
  return text;
}

ParticipantKey parse_participant_key(std::string_view dotted) {
  ParticipantKey key{};
  const std::string text(dotted);
  unsigned v[12];
  char end = 0;
  if (std::sscanf(text.c_str(), "%2x.%2x.%2x.%2x.%2x.%2x.%2x.%2x.%2x.%2x.%2x.%2x%c", &v[0], &v[1], &v[2],
                  &v[3], &v[4], &v[5], &v[6], &v[7], &v[8], &v[9], &v[10], &v[11], &end) != 12) {
    throw std::invalid_argument("'" + text + "' is no GUID prefix (12 dotted hex bytes)");
  }
  for (std::size_t i = 0; i < key.size(); ++i) key[i] = static_cast<std::uint8_t>(v[i]);
  return key;
}

}  // namespace covernet::dds
