// A sample as the CDR bytes the middleware carries (the fastddsgen PubSubType's serialize into a
// SerializedPayload_t: 4-byte encapsulation header, then XCDR1), and back. Used to record
// samples (services/record) and to decode recordings.
#pragma once

#include <fastdds/rtps/common/SerializedPayload.h>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

namespace helix::dds {

// Fills `out` with the sample's CDR bytes; false if the type cannot serialize it.
template <class PubSubType>
bool encode(const typename PubSubType::type& sample, std::vector<std::uint8_t>& out) {
  PubSubType type;
  auto* data = const_cast<typename PubSubType::type*>(&sample);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(data)());
  if (!type.serialize(data, &payload)) {
    return false;
  }
  out.assign(payload.data, payload.data + payload.length);
  return true;
}

// Decodes CDR bytes into `sample`; false (never a throw) when they are not a sample of the type
// (cut short, a bad encapsulation, an out-of-bounds string).
template <class PubSubType>
bool decode(std::span<const std::uint8_t> bytes, typename PubSubType::type& sample) {
  if (bytes.size() < 4) {
    return false;
  }
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  try {
    return type.deserialize(&payload, &sample);
  } catch (...) {
    return false;
  }
}

}  // namespace helix::dds
