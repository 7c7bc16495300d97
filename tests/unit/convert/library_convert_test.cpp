// The motion library across the topic contract (services/convert): every libcore field survives
// to_idl -> from_idl exactly, and a sample that would be an unsound library (the smoother and
// `helix library fetch` receive libraries this way) is refused naming the record and the field.
#include "library_convert.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "fixtures.hpp"

namespace helix::convert {
namespace {

namespace fx = library::fixtures;

std::string rejection_of(const helix::MotionLibrary& sample) {
  try {
    from_idl(sample);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

library::MotionLibrary turning_library() {
  library::MotionLibrary lib = fx::small_library();
  lib.trims[1].condition.turn_rate = -0.15;
  lib.trims[1].condition.climb_rate = 1.5;
  lib.trims[1].condition.altitude = 250.0;
  lib.trims[1].condition.sideslip = fx::kNegZero;
  lib.trims[1].omega_body = library::Vec3d(0.01, -0.04, -0.14);
  lib.trims[1].attitude = {0.0, -0.02, -0.2};
  lib.trims[1].controls = {-0.005, 0.03, 0.21, 0.09};
  lib.trims[1].power_required = 8.5e5;
  lib.trims[1].report = {true, 9, 2, 3, 1e-11, 0.0, 0.5, 0.002};
  lib.maneuvers[0].verification = {true, 0.01, 0.02, 0.03, 0.04, 0.05};
  return lib;
}

TEST(LibraryConvert, EveryFieldSurvivesTheRoundTrip) {
  const library::MotionLibrary lib = turning_library();
  const helix::MotionLibrary sample = to_idl(lib);
  EXPECT_EQ(sample.schema_version(), helix::SCHEMA_VERSION);
  EXPECT_EQ(sample.trims()[1].condition().turn_rate(), -0.15);
  EXPECT_EQ(from_idl(sample), lib);
}

TEST(LibraryConvert, AnUnsoundSampleIsRefusedWithTheReason) {
  const helix::MotionLibrary good = to_idl(fx::small_library());
  ASSERT_EQ(rejection_of(good), "accepted");
  const std::string prefix = "motion library sample: invalid library: ";

  helix::MotionLibrary bad = good;
  bad.maneuvers()[0].delta_rotation().m()[0] = 2.0;
  EXPECT_EQ(rejection_of(bad).rfind(prefix + "maneuvers[0] (id 1 \"a->b\"): delta_rotation is not "
                                             "a rotation",
                                    0),
            0u)
      << rejection_of(bad);

  bad = good;
  bad.trims()[1].id(1);  // and maneuver 1 now arrives at a trim 2 that is not there
  EXPECT_EQ(rejection_of(bad),
            prefix + "trims[1] (id 1 \"b\"): duplicate trim id 1 (also trims[0]) (and 1 more)");

  bad = good;
  bad.maneuvers()[0].to_trim_id(9);
  EXPECT_EQ(rejection_of(bad), prefix +
                                   "maneuvers[0] (id 1 \"a->b\"): to_trim 9 is not a trim of the "
                                   "library (dangling trim id)");

  bad = good;
  bad.maneuvers()[0].duration(-4.0);
  EXPECT_EQ(
      rejection_of(bad).rfind(prefix + "maneuvers[0] (id 1 \"a->b\"): duration is negative", 0), 0u)
      << rejection_of(bad);

  bad = good;
  bad.maneuvers()[0].samples()[1].load_factor(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(rejection_of(bad),
            prefix + "maneuvers[0] (id 1 \"a->b\").samples[1]: load_factor is nan");

  bad = good;
  bad.trims()[0].condition().speed(std::numeric_limits<double>::infinity());
  EXPECT_EQ(rejection_of(bad), prefix + "trims[0] (id 1 \"a\"): condition.speed is inf");

  bad = good;
  bad.schema_version(helix::SCHEMA_VERSION + 1);
  EXPECT_NE(rejection_of(bad).find("schema version"), std::string::npos);
}

}  // namespace
}  // namespace helix::convert
