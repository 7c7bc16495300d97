// A stream of sensor samples as the estimator's readers get them: records of [kind: 1 byte]
// [length: 2 bytes, little endian][CDR bytes], kind % 4 = IMU, GNSS, heading, air data. Each is a
// sample or dropped; samples go through to_estimator into the Estimator, whose estimate is
// finite whenever its status says OK.
#include <algorithm>

#include "estimate_convert.hpp"
#include "estimator/estimator.hpp"
#include "fuzz_input.hpp"
#include "helix_dds/cdr.hpp"
#include "vehiclePubSubTypes.h"

namespace {

template <class PubSubType>
void feed(helix::estimator::Estimator& e, std::span<const std::uint8_t> bytes) {
  typename PubSubType::type sample;
  if (helix::dds::decode<PubSubType>(bytes, sample)) {
    e.update(helix::convert::to_estimator(sample));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace helix;
  static auto* e = new estimator::Estimator(estimator::EstimatorConfig{});
  e->reset();
  double last = 0.0;
  std::size_t at = 0;
  while (at + 3 <= size) {
    const int kind = data[at] % 4;
    const std::size_t length = data[at + 1] | (static_cast<std::size_t>(data[at + 2]) << 8);
    at += 3;
    const auto bytes = fuzz::bytes_of(data + at, std::min(length, size - at));
    at += bytes.size();
    switch (kind) {
      case 0:
        feed<helix::ImuSamplePubSubType>(*e, bytes);
        break;
      case 1:
        feed<helix::GnssSamplePubSubType>(*e, bytes);
        break;
      case 2:
        feed<helix::HeadingSamplePubSubType>(*e, bytes);
        break;
      default:
        feed<helix::AirDataSamplePubSubType>(*e, bytes);
        break;
    }
    if (e->initialised()) last = e->estimate().time;
  }
  const auto& status = e->check(last);
  if (status.ok()) {
    const auto& x = e->estimate().state;
    if (!x.r_ned.allFinite() || !x.v_ned.allFinite() || !e->covariance().allFinite()) {
      fuzz::broken("the estimator says OK on a non-finite estimate");
    }
  }
  return 0;
}
