// The motion library (library.idl) both ways. libcore -> IDL -> libcore gives back every field
// (distinct full-mantissa values); IDL -> libcore -> IDL gives back every field libcore keeps and
// recomputes the derived ones: v_ned = alpha_T v_T (24c), checked against an independently
// built rotation, the library's n_max (DEFAULT_N_MAX) and the schema version. A sample that
// cannot be a library (another schema version, or one library::validate_library finds unsound)
// is refused with the record and the field named. The fixture is a sound library: magnitudes
// positive, ΔR a rotation, sample times in order.
#include "library_convert.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "common_convert.hpp"
#include "distinct.hpp"
#include "reference.hpp"

namespace helix::convert::test {
namespace {

vehicle::FlightCondition condition(Distinct& d) {
  vehicle::FlightCondition c;
  c.speed = d.positive();
  c.climb_rate = d.value();
  c.turn_rate = d.value();
  c.altitude = d.value();
  c.sideslip = d.value();
  return c;
}

library::SolverReport report(Distinct& d, bool converged) {
  library::SolverReport r;
  r.converged = converged;
  r.iterations = static_cast<int>(d.id());
  r.outer_iterations = static_cast<int>(d.id());
  r.grid_elements = static_cast<int>(d.id());
  r.residual = d.positive();
  r.constraint_violation = d.positive();
  r.optimality = d.positive();
  r.solve_time = d.positive();
  return r;
}

library::Trim trim(Distinct& d) {
  library::Trim t;
  t.id = d.id();
  t.name = "trim-" + std::to_string(t.id);
  t.condition = condition(d);
  t.v_body = d.vec3();
  t.attitude = d.attitude();
  t.omega_body = t.alpha().transpose() * Vec3d(0.0, 0.0, t.turn_rate());  // (24d)
  t.controls = d.controls();
  t.power_required = d.value();
  t.load_factor = d.positive();
  t.report = report(d, true);
  return t;
}

library::ManeuverSample sample(Distinct& d, double t) {
  library::ManeuverSample s;
  s.t = t;
  s.r_local = d.vec3();
  s.v_body = d.vec3();
  s.omega_body = d.vec3();
  s.attitude = d.attitude();
  s.controls = d.controls();
  s.load_factor = d.positive();
  return s;
}

library::Maneuver maneuver(Distinct& d, std::uint32_t from, std::uint32_t to) {
  library::Maneuver m;
  m.id = d.id();
  m.name = "maneuver-" + std::to_string(m.id);
  m.from_trim = from;
  m.to_trim = to;
  m.duration = d.positive();
  m.delta_r_local = d.vec3();
  m.delta_rotation = alpha_321(d.attitude());  // a rotation (28) of distinct entries
  m.delta_chi = d.value();
  m.max_load_factor = d.positive();
  m.n_max = d.positive();
  m.report = report(d, false);
  m.verification = {true, d.positive(), d.positive(), d.positive(), d.positive(), d.positive()};
  m.samples = {sample(d, 0.0), sample(d, m.duration / 3.0), sample(d, m.duration)};
  return m;
}

library::MotionLibrary distinct_library() {
  Distinct d;
  library::MotionLibrary lib;
  lib.library_id = "lynx-distinct";
  lib.vehicle_name = "lynx";
  lib.revision = 0x123456789abcdefULL;
  lib.trims = {trim(d), trim(d)};
  lib.maneuvers = {maneuver(d, lib.trims[0].id, lib.trims[1].id),
                   maneuver(d, lib.trims[1].id, lib.trims[0].id)};
  return lib;
}

TEST(LibraryConvert, LibcoreToIdlToLibcoreGivesEveryFieldBack) {
  const library::MotionLibrary lib = distinct_library();
  const library::MotionLibrary back = from_idl(to_idl(lib));
  EXPECT_EQ(back.library_id, lib.library_id);
  EXPECT_EQ(back.vehicle_name, lib.vehicle_name);
  EXPECT_EQ(back.revision, lib.revision);
  ASSERT_EQ(back.trims.size(), lib.trims.size());
  for (std::size_t i = 0; i < lib.trims.size(); ++i) {
    EXPECT_TRUE(back.trims[i] == lib.trims[i]) << lib.trims[i].name;  // the defaulted ==
  }
  ASSERT_EQ(back.maneuvers.size(), lib.maneuvers.size());
  for (std::size_t i = 0; i < lib.maneuvers.size(); ++i) {
    EXPECT_TRUE(back.maneuvers[i] == lib.maneuvers[i]) << lib.maneuvers[i].name;
  }
  EXPECT_TRUE(back == lib);
}

TEST(LibraryConvert, IdlToLibcoreToIdlKeepsTheSampleAndDerivesTheRest) {
  const helix::MotionLibrary idl = to_idl(distinct_library());
  const helix::MotionLibrary again = to_idl(from_idl(idl));
  EXPECT_TRUE(again == idl);  // generated operator==: every field of every nested struct
  EXPECT_EQ(idl.schema_version(), helix::SCHEMA_VERSION);
  EXPECT_EQ(idl.n_max(), helix::DEFAULT_N_MAX);
  for (const helix::TrimPrimitive& t : idl.trims()) {
    const Vec3d v_ned = alpha_321(from_idl(t.attitude())) * from_idl(t.v_body());
    EXPECT_LT((from_idl(t.v_ned()) - v_ned).norm(), 1e-12 * v_ned.norm()) << t.name();
  }
}

TEST(LibraryConvert, FlightConditionAndSolverReportRoundTrip) {
  Distinct d;
  const vehicle::FlightCondition c = condition(d);
  EXPECT_TRUE(from_idl(to_idl(c)) == c);  // the defaulted ==: every field, bit for bit
  const library::SolverReport r = report(d, true);
  EXPECT_TRUE(from_idl(to_idl(r)) == r);
}

std::string refusal(const helix::MotionLibrary& sample) {
  try {
    from_idl(sample);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(LibraryConvert, UnusableSamplesAreRefusedNamingTheField) {
  const helix::MotionLibrary good = to_idl(distinct_library());
  ASSERT_EQ(refusal(good), "");
  const std::string invalid = "motion library sample: invalid library: ";
  const auto expect_refused = [&](const helix::MotionLibrary& bad, const std::string& record,
                                  const std::string& problem) {
    const std::string why = refusal(bad);
    EXPECT_EQ(why.rfind(invalid + record, 0), 0u) << why;
    EXPECT_NE(why.find(problem), std::string::npos) << why;
  };
  helix::MotionLibrary old = good;
  old.schema_version(helix::SCHEMA_VERSION - 1);
  EXPECT_NE(refusal(old).find("schema version"), std::string::npos) << refusal(old);
  helix::MotionLibrary dangling = good;
  dangling.maneuvers()[1].to_trim_id(77);
  expect_refused(dangling, "maneuvers[1] (id ",
                 "to_trim 77 is not a trim of the library (dangling trim id)");
  helix::MotionLibrary nan = good;
  nan.maneuvers()[0].duration(std::numeric_limits<double>::quiet_NaN());
  expect_refused(nan, "maneuvers[0] (id ", "duration is nan");
  helix::MotionLibrary nan_trim = good;
  nan_trim.trims()[0].attitude().theta(std::numeric_limits<double>::infinity());
  expect_refused(nan_trim, "trims[0] (id ", "attitude.theta is inf");
  helix::MotionLibrary not_rotation = good;
  not_rotation.maneuvers()[0].delta_rotation().m()[0] = 2.0;
  expect_refused(not_rotation, "maneuvers[0] (id ", "delta_rotation is not a rotation");
  helix::MotionLibrary duplicate = good;
  duplicate.trims()[1].id(good.trims()[0].id());
  expect_refused(duplicate, "trims[1] (id ", "duplicate trim id");
  helix::MotionLibrary negative = good;
  negative.trims()[1].condition().speed(-3.0);
  expect_refused(negative, "trims[1] (id ", "condition.speed is negative (-3)");
  helix::MotionLibrary late = good;
  late.maneuvers()[1].samples()[1].t(-1.0);
  expect_refused(late, "maneuvers[1] (id ", ".samples[1]: t is negative (-1)");
}

}  // namespace
}  // namespace helix::convert::test
