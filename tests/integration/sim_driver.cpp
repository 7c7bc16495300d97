// Test driver for helix-sim over real DDS. `drive`: answers every lock-step SimClock tick with an
// ActuatorCommand holding the step-0 controls (the trim), checks and prints how well the received
// truth holds the trim, optionally injects a NaN and awaits it on Health. `listen`: records the
// VehicleState samples it receives. `hold`: one real-time command, held by the sim. Both write
// received truth in the flight-log CSV layout.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <type_traits>

#include "controlPubSubTypes.h"
#include "healthPubSubTypes.h"
#include "helix_dds/cli_options.hpp"
#include "helix_dds/endpoints.hpp"
#include "simPubSubTypes.h"
#include "vehiclePubSubTypes.h"

namespace {

namespace hd = helix::dds;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

struct Options : hd::VehicleServiceOptions {
  std::string out;
  double timeout = 10.0;
  std::uint64_t steps = 500;  // drive: answers steps 0..steps-1; listen: samples to receive
  long long nan_at = -1;
  std::string expect_health;
  std::string command_vehicle_id;  // drive: vehicle id put on the commands (default: --vehicle-id)
  std::uint32_t schema_version = helix::SCHEMA_VERSION;  // drive: put on the commands
  int command_readers = 1;  // drive: readers of the commands to match before step 0 (a recorder)
  double speed = 0.0, climb_rate = 0.0, turn_rate = 0.0;
  double speed_tol = -1.0, climb_tol = -1.0, turn_tol = -1.0;  // < 0: not checked
};

double seconds(const helix::Time& t) { return t.sec() + t.nanosec() * 1e-9; }

void write_csv(const std::string& path, const std::map<std::uint64_t, helix::VehicleState>& all) {
  std::ofstream out(path);
  out << "t,r_n,r_e,r_d,v_n,v_e,v_d,phi,theta,psi,p,q,r,a1,b1,theta0_mr,theta0_tr\n";
  char buffer[32];
  for (const auto& [k, s] : all) {
    const double v[17] = {
        seconds(s.stamp()),      s.r_ned().x(),      s.r_ned().y(),      s.r_ned().z(),
        s.v_ned().x(),           s.v_ned().y(),      s.v_ned().z(),      s.attitude().phi(),
        s.attitude().theta(),    s.attitude().psi(), s.omega_body().x(), s.omega_body().y(),
        s.omega_body().z(),      s.controls().a1(),  s.controls().b1(),  s.controls().theta0_mr(),
        s.controls().theta0_tr()};
    for (int i = 0; i < 17; ++i) {
      std::snprintf(buffer, sizeof buffer, "%.17g", v[i]);
      out << (i > 0 ? "," : "") << buffer;
    }
    out << '\n';
  }
}

// Omega = (alpha omega_body).e3 with alpha from the Euler 3-2-1 angles.
double turn_rate(const helix::VehicleState& s) {
  const double phi = s.attitude().phi(), theta = s.attitude().theta();
  const auto& w = s.omega_body();
  return -std::sin(theta) * w.x() + std::sin(phi) * std::cos(theta) * w.y() +
         std::cos(phi) * std::cos(theta) * w.z();
}

bool accept(const helix::VehicleState& s, const Options& o) {
  return s.schema_version() == helix::SCHEMA_VERSION && s.vehicle_id().to_string() == o.vehicle_id;
}

int g_imu = 0, g_gnss = 0, g_heading = 0, g_air_data = 0;

// Counts the sensor samples of our vehicle with the right schema version.
template <class R1, class R2, class R3, class R4>
void count_sensors(R1& imu, R2& gnss, R3& heading, R4& air_data, const Options& o) {
  auto drain = [&o](auto& reader, int& count) {
    typename std::remove_reference_t<decltype(reader)>::Sample s;
    while (reader.take(s)) {
      if (s.schema_version() == helix::SCHEMA_VERSION &&
          s.vehicle_id().to_string() == o.vehicle_id) {
        ++count;
      }
    }
  };
  drain(imu, g_imu);
  drain(gnss, g_gnss);
  drain(heading, g_heading);
  drain(air_data, g_air_data);
}

// Health keeps only the last beat per service: watched throughout, not just at the end.
void check_health(hd::Reader<helix::HealthPubSubType>& health, const Options& o,
                  std::string* seen) {
  helix::Health h;
  while (health.take(h)) {
    if (!o.expect_health.empty() && seen->empty() &&
        h.service().to_string() == "helix-sim/" + o.vehicle_id &&
        h.state() == helix::HEALTH_STATE_DEGRADED &&
        h.last_error().find(o.expect_health) != std::string::npos) {
      *seen = h.last_error();
    }
  }
}

int listen(const Options& o) {
  hd::Participant participant(hd::participant_options(o.dds, "sim-driver-listen"));
  hd::Reader<helix::VehicleStatePubSubType> states(participant, helix::TOPIC_VEHICLE_STATE);
  std::cout << "listening" << std::endl;
  std::map<std::uint64_t, helix::VehicleState> all;
  std::uint64_t index = 0;
  const auto deadline = Clock::now() + std::chrono::milliseconds(std::llround(o.timeout * 1e3));
  helix::VehicleState s;
  while (all.size() < o.steps && Clock::now() < deadline) {
    if (states.take(s, 100ms) && accept(s, o)) {
      all[index++] = s;
    }
  }
  if (!o.out.empty()) {
    write_csv(o.out, all);
  }
  std::cout << "received " << all.size() << " VehicleState samples" << std::endl;
  return all.size() == o.steps ? 0 : 1;
}

int drive(const Options& o) {
  hd::Participant participant(hd::participant_options(o.dds, "sim-driver"));
  hd::Reader<helix::SimClockPubSubType> clocks(participant, helix::TOPIC_SIM_CLOCK);
  hd::Reader<helix::VehicleStatePubSubType> states(participant, helix::TOPIC_VEHICLE_STATE);
  hd::Reader<helix::HealthPubSubType> health(participant, helix::TOPIC_HEALTH);
  hd::Reader<helix::ImuSamplePubSubType> imu(participant, helix::TOPIC_IMU);
  hd::Reader<helix::GnssSamplePubSubType> gnss(participant, helix::TOPIC_GNSS);
  hd::Reader<helix::HeadingSamplePubSubType> heading(participant, helix::TOPIC_HEADING);
  hd::Reader<helix::AirDataSamplePubSubType> air_data(participant, helix::TOPIC_AIR_DATA);
  // The command writer comes last: when helix-sim sees it (and starts), both readers have
  // matched its writers, so step 0 is not lost.
  if (!clocks.wait_for_matched(1, 30s) || !states.wait_for_matched(1, 30s)) {
    std::cerr << "sim-driver: no helix-sim (SimClock, VehicleState writers) within 30 s"
              << std::endl;
    return 1;
  }
  std::this_thread::sleep_for(200ms);
  hd::Writer<helix::ActuatorCommandPubSubType> commands(participant, helix::TOPIC_ACTUATOR_COMMAND);
  // The sim starts once it sees this writer; other readers (a recorder) must match before the
  // first command, or a fast lock-step run is over before they hear one.
  if (!commands.wait_for_matched(o.command_readers, 30s)) {
    std::cerr << "sim-driver: " << commands.matched() << " of " << o.command_readers
              << " command readers matched within 30 s" << std::endl;
    return 1;
  }
  std::cout << "driver ready" << std::endl;

  std::string health_seen;  // last_error of the expected DEGRADED beat, once seen
  std::map<std::uint64_t, helix::VehicleState> all;
  std::set<std::uint64_t> ticks;
  std::uint64_t next = 0;  // next step to answer
  bool finished = false;
  helix::Controls trim;
  Clock::time_point started{}, last_progress = Clock::now();
  const auto timeout = std::chrono::milliseconds(std::llround(o.timeout * 1e3));
  helix::SimClock clock;
  helix::VehicleState s;
  while (!(finished && all.size() > o.steps)) {
    const bool waiting = ticks.count(next) > 0;
    if (clocks.take(clock, waiting ? 1ms : 50ms) &&
        clock.schema_version() == helix::SCHEMA_VERSION) {
      if (clock.state() == helix::SIM_RUN_STATE_FINISHED) {
        finished = true;
      } else {
        ticks.insert(clock.step());
      }
    }
    while (states.take(s)) {
      if (accept(s, o)) {
        if (all.empty()) {
          trim = s.controls();
          started = Clock::now();
        }
        all[s.sim_step()] = s;
      }
    }
    count_sensors(imu, gnss, heading, air_data, o);
    check_health(health, o, &health_seen);
    if (!all.empty() && next < o.steps && ticks.count(next) > 0) {
      helix::ActuatorCommand c;
      c.schema_version(o.schema_version);
      c.vehicle_id(o.command_vehicle_id.empty() ? o.vehicle_id : o.command_vehicle_id);
      c.stamp(all.rbegin()->second.stamp());
      c.sequence_number(next);
      c.sim_step(next);
      c.estimate_stamp(all.rbegin()->second.stamp());
      c.control_mode(helix::CONTROL_MODE_TRIM_HOLD);
      helix::Controls u = trim;
      if (static_cast<long long>(next) == o.nan_at) {
        u.a1(std::numeric_limits<double>::quiet_NaN());
      }
      c.controls(u);
      commands.write(c);
      ++next;
      last_progress = Clock::now();
    }
    if (Clock::now() - last_progress > timeout) {
      std::cerr << "sim-driver: no progress for " << o.timeout << " s (answered " << next
                << " steps, " << all.size() << " states, finished " << finished << ")" << std::endl;
      return 1;
    }
  }
  const double wall = std::chrono::duration<double>(Clock::now() - started).count();
  const auto drain = Clock::now() + 300ms;
  while (Clock::now() < drain) {
    count_sensors(imu, gnss, heading, air_data, o);
    check_health(health, o, &health_seen);
    std::this_thread::sleep_for(10ms);
  }
  std::printf("sensors received: imu %d, gnss %d, heading %d, air_data %d\n", g_imu, g_gnss,
              g_heading, g_air_data);
  const double sim_time = seconds(all.rbegin()->second.stamp());
  std::printf(
      "lock-step over DDS: %llu steps in %.3f s wall: %.0f steps/s, %.1f sim s per wall s\n",
      static_cast<unsigned long long>(next), wall, next / wall, sim_time / wall);
  if (!o.out.empty()) {
    write_csv(o.out, all);
  }
  double e_speed = 0.0, e_climb = 0.0, e_turn = 0.0;
  for (const auto& [k, st] : all) {
    const auto& v = st.v_ned();
    e_speed = std::max(
        e_speed, std::abs(std::sqrt(v.x() * v.x() + v.y() * v.y() + v.z() * v.z()) - o.speed));
    e_climb = std::max(e_climb, std::abs(-v.z() - o.climb_rate));
    e_turn = std::max(e_turn, std::abs(turn_rate(st) - o.turn_rate));
  }
  std::printf(
      "trim hold over %.2f s (%zu states): max |speed - V| %.3e m/s, max |climb - Vz| %.3e m/s, "
      "max |turn - Omega| %.3e rad/s\n",
      sim_time, all.size(), e_speed, e_climb, e_turn);
  int status = 0;
  if ((o.speed_tol >= 0 && e_speed > o.speed_tol) || (o.climb_tol >= 0 && e_climb > o.climb_tol) ||
      (o.turn_tol >= 0 && e_turn > o.turn_tol)) {
    std::printf("trim NOT held (bounds: speed %g, climb %g, turn %g)\n", o.speed_tol, o.climb_tol,
                o.turn_tol);
    status = 2;
  }
  if (!o.expect_health.empty()) {
    const auto deadline = Clock::now() + 5s;
    while (health_seen.empty() && Clock::now() < deadline) {
      check_health(health, o, &health_seen);
      std::this_thread::sleep_for(20ms);
    }
    if (health_seen.empty()) {
      std::printf("health: no DEGRADED beat with '%s'\n", o.expect_health.c_str());
      status = 3;
    } else {
      std::printf("health: DEGRADED: %s\n", health_seen.c_str());
    }
  }
  return status;
}

// Real time: one command (the first received controls with a1 + 0.01 rad), then watches the
// actuators settle on it and stay there (zero-order hold) until the run finishes.
int hold(const Options& o) {
  hd::Participant participant(hd::participant_options(o.dds, "sim-driver-hold"));
  hd::Reader<helix::SimClockPubSubType> clocks(participant, helix::TOPIC_SIM_CLOCK);
  hd::Reader<helix::VehicleStatePubSubType> states(participant, helix::TOPIC_VEHICLE_STATE);
  hd::Writer<helix::ActuatorCommandPubSubType> commands(participant, helix::TOPIC_ACTUATOR_COMMAND);
  std::cout << "driver ready" << std::endl;
  const auto deadline = Clock::now() + std::chrono::milliseconds(std::llround(o.timeout * 1e3));
  bool sent = false, finished = false;
  double commanded = 0.0;
  helix::VehicleState s, last;
  helix::SimClock clock;
  std::uint64_t received = 0;
  while (!finished && Clock::now() < deadline) {
    if (clocks.take(clock, 20ms) && clock.state() == helix::SIM_RUN_STATE_FINISHED) {
      finished = true;
    }
    while (states.take(s)) {
      if (!accept(s, o)) {
        continue;
      }
      last = s;
      ++received;
      if (!sent && commands.matched() > 0) {
        helix::ActuatorCommand c;
        c.schema_version(helix::SCHEMA_VERSION);
        c.vehicle_id(o.vehicle_id);
        c.control_mode(helix::CONTROL_MODE_MANUAL);
        helix::Controls u = s.controls();
        commanded = u.a1() + 0.01;
        u.a1(commanded);
        c.controls(u);
        commands.write(c);
        sent = true;
      }
    }
  }
  std::printf(
      "hold: %llu states, commanded a1 %.6f rad, final actuator a1 %.6f rad at t = %.2f s\n",
      static_cast<unsigned long long>(received), commanded, last.controls().a1(),
      seconds(last.stamp()));
  return sent && finished && std::abs(last.controls().a1() - commanded) < 1e-6 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sim-driver: drives helix-sim in lock-step, or listens to VehicleState"};
  Options o;
  hd::add_vehicle_service_options(app, o, "Vehicle whose topics are driven");
  std::string mode;
  app.add_option("mode", mode, "drive | listen | hold")
      ->required()
      ->check(CLI::IsMember({"drive", "listen", "hold"}));
  app.add_option("--out", o.out, "Write the received truth here (flight-log CSV)");
  app.add_option("--timeout", o.timeout, "drive: s without progress; listen: s in total");
  app.add_option("--steps", o.steps, "drive: steps to answer; listen: samples to receive");
  app.add_option("--nan-at", o.nan_at, "drive: step whose command carries a1 = NaN");
  app.add_option("--expect-health", o.expect_health, "drive: await a DEGRADED Health with this");
  app.add_option("--command-vehicle-id", o.command_vehicle_id, "drive: vehicle id of the commands");
  app.add_option("--schema-version", o.schema_version, "drive: schema version of the commands");
  app.add_option("--command-readers", o.command_readers,
                 "drive: readers of the commands to match before answering step 0");
  app.add_option("--speed", o.speed);
  app.add_option("--climb-rate", o.climb_rate);
  app.add_option("--turn-rate", o.turn_rate);
  app.add_option("--speed-tol", o.speed_tol);
  app.add_option("--climb-tol", o.climb_tol);
  app.add_option("--turn-tol", o.turn_tol);
  try {
    app.parse(argc, argv);
    return mode == "drive" ? drive(o) : mode == "listen" ? listen(o) : hold(o);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "sim-driver: " << e.what() << std::endl;
    return 1;
  }
}
