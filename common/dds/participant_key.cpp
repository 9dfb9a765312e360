#include "dds/participant_key.hpp"

#include <cstdio>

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

}  // namespace covernet::dds
