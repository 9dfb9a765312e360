#pragma once
// A generated IDL sample as the bytes DDS would put on the wire (CDR, with
// its encapsulation header), and back: for keeping samples on disk (see
// core/lockstep/published_steps_log.hpp). Throws DdsError if the bytes are not a T.

#include <cstring>
#include <string>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "dds/error.hpp"
#include "dds/type_support.hpp"

namespace covernet::dds {

template <class T>
std::string to_cdr_bytes(const T& sample) {
  pubsub_type_t<T> type;
  // The generated serialiser takes void* but only reads the sample.
  void* data = const_cast<T*>(&sample);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(data)());
  if (!type.serialize(data, &payload)) throw DdsError(std::string("cannot encode a ") + type.getName());
  return std::string(reinterpret_cast<const char*>(payload.data), payload.length);
}

template <class T>
T from_cdr_bytes(const std::string& bytes) {
  pubsub_type_t<T> type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  if (!bytes.empty()) std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  T sample;
  bool ok = false;
  try {
    ok = type.deserialize(&payload, &sample);
  } catch (const std::exception&) {
    ok = false;  // fastcdr throws NotEnoughMemoryException on truncated input
  }
  if (!ok) throw DdsError(std::string("bytes are not a valid ") + type.getName());
  return sample;
}

}  // namespace covernet::dds
