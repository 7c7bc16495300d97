// A sample as the CDR bytes the middleware carries (the fastddsgen PubSubType's serialize into a
// SerializedPayload_t: 4-byte encapsulation header, then XCDR1), and back, through the type every
// reader of the DDS layer registers (CheckedType). Used to record samples (services/record), to
// decode recordings, and by the fuzzers of the contract's types (tests/fuzz).
#pragma once

#include <fastdds/rtps/common/SerializedPayload.h>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

namespace helix::dds {

// The fastddsgen type with a deserialize that never throws: fastcdr throws on bytes that are
// not a sample (a boolean byte other than 0 or 1 raises BadParamException, which the generated
// code does not catch), and Fast DDS 2.9 lets the exception out of take_next_sample, so one
// malformed sample from any peer stopped the service that read it. Such a sample is dropped.
template <class PubSubType>
class CheckedType final : public PubSubType {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return PubSubType::deserialize(payload, data);
    } catch (...) {
      return false;
    }
  }
};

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

// Decodes CDR bytes into `sample` as a reader does (CheckedType); false (never a throw) when
// they are not a sample of the type (cut short, a bad encapsulation or boolean, an
// out-of-bounds string).
template <class PubSubType>
bool decode(std::span<const std::uint8_t> bytes, typename PubSubType::type& sample) {
  if (bytes.size() < 4) {
    return false;
  }
  CheckedType<PubSubType> type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  return type.deserialize(&payload, &sample);
}

}  // namespace helix::dds
