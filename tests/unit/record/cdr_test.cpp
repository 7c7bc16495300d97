// The CDR bytes a recording stores (helix_dds/cdr.hpp): a sample decodes to itself, the bytes
// start with the little-endian CDR encapsulation (0x00 0x01) and a cut or foreign payload is
// refused without a throw.
#include <gtest/gtest.h>

#include "helix_dds/cdr.hpp"
#include "vehiclePubSubTypes.h"

namespace helix::dds {
namespace {

helix::VehicleState state() {
  helix::VehicleState s;
  s.schema_version(helix::SCHEMA_VERSION);
  s.vehicle_id("lynx-1");
  s.sim_step(123456789012ull);
  helix::Vec3 r;
  r.x(1.0 / 3.0);
  r.y(-2.5e-300);
  r.z(-100.125);
  s.r_ned(r);
  s.load_factor(1.2345678901234567);
  return s;
}

TEST(Cdr, SampleRoundTripsAndStartsWithTheEncapsulation) {
  std::vector<std::uint8_t> bytes;
  ASSERT_TRUE(encode<helix::VehicleStatePubSubType>(state(), bytes));
  ASSERT_GT(bytes.size(), 4u);
  EXPECT_EQ(bytes[0], 0x00);  // CDR_LE encapsulation identifier
  EXPECT_EQ(bytes[1], 0x01);
  helix::VehicleState back;
  ASSERT_TRUE(decode<helix::VehicleStatePubSubType>(bytes, back));
  EXPECT_EQ(back, state());
}

TEST(Cdr, CutOrForeignBytesAreRefused) {
  std::vector<std::uint8_t> bytes;
  ASSERT_TRUE(encode<helix::VehicleStatePubSubType>(state(), bytes));
  helix::VehicleState back;
  for (std::size_t n : {std::size_t{0}, std::size_t{3}, std::size_t{12}, bytes.size() - 1}) {
    EXPECT_FALSE(
        decode<helix::VehicleStatePubSubType>(std::span<const std::uint8_t>(bytes.data(), n), back))
        << n << " bytes";
  }
}

}  // namespace
}  // namespace helix::dds
