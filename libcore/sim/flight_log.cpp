#include "sim/flight_log.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "kinematics/euler.hpp"
#include "sim/dynamics.hpp"

namespace helix::sim {

namespace {

constexpr int kColumns = 17;

}  // namespace

FlightLogRow to_log_row(const Truth& truth) {
  FlightLogRow row;
  row.t = truth.time;
  row.r_ned = truth.state.r_ned;
  row.v_ned = truth.velocity_ned;
  row.attitude = truth.state.attitude;
  row.omega_body = truth.state.omega_body;
  row.controls = truth.actuators;
  return row;
}

Truth to_truth(const FlightLogRow& row, const FlightLogRow* previous, std::uint64_t step,
               double gravity) {
  Truth truth;
  truth.step = step;
  truth.time = row.t;
  truth.state.r_ned = row.r_ned;
  truth.state.attitude = row.attitude;
  truth.state.omega_body = row.omega_body;
  const kinematics::Mat3<double> alpha = truth.state.alpha();
  truth.state.v_body = alpha.transpose() * row.v_ned;
  truth.velocity_ned = row.v_ned;
  truth.air_velocity_body = truth.state.v_body;
  truth.airspeed = row.v_ned.norm();
  Vec3 accel_ned = Vec3::Zero();
  if (previous != nullptr && row.t > previous->t) {
    accel_ned = (row.v_ned - previous->v_ned) / (row.t - previous->t);
  }
  truth.specific_force_body = specific_force_body(alpha, accel_ned, gravity);
  truth.load_factor = truth.specific_force_body.norm() / gravity;
  truth.actuators = row.controls;
  return truth;
}

namespace {
std::ofstream open_log(const std::string& path, bool overwrite) {
  std::error_code ec;
  if (!overwrite && std::filesystem::exists(path, ec)) {
    throw FlightLogError("flight log '" + path + "': already exists, not overwritten");
  }
  return std::ofstream(path);
}
}  // namespace

FlightLogWriter::FlightLogWriter(const std::string& path, bool overwrite)
    : path_(path), out_(open_log(path, overwrite)) {
  if (!out_) {
    throw FlightLogError("flight log '" + path + "': cannot open for writing");
  }
  out_ << kFlightLogHeader << '\n';
}

void FlightLogWriter::write(const FlightLogRow& r) {
  const double v[kColumns] = {r.t,
                              r.r_ned.x(),
                              r.r_ned.y(),
                              r.r_ned.z(),
                              r.v_ned.x(),
                              r.v_ned.y(),
                              r.v_ned.z(),
                              r.attitude.phi,
                              r.attitude.theta,
                              r.attitude.psi,
                              r.omega_body.x(),
                              r.omega_body.y(),
                              r.omega_body.z(),
                              r.controls.a1,
                              r.controls.b1,
                              r.controls.theta0_mr,
                              r.controls.theta0_tr};
  char buffer[32];
  for (int i = 0; i < kColumns; ++i) {
    std::snprintf(buffer, sizeof buffer, "%.17g", v[i]);
    out_ << (i > 0 ? "," : "") << buffer;
  }
  out_ << '\n';
  if (!out_) {
    throw FlightLogError("flight log '" + path_ + "': write failed");
  }
}

FlightLog read_flight_log(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    throw FlightLogError("flight log '" + path + "': not a regular file");
  }
  if (!ec && std::filesystem::is_regular_file(status) &&
      std::filesystem::file_size(path, ec) > kMaxFlightLogBytes && !ec) {
    throw FlightLogError("flight log '" + path + "': larger than " +
                         std::to_string(kMaxFlightLogBytes >> 20) + " MiB");
  }
  std::ifstream in(path);
  if (!in) {
    throw FlightLogError("flight log '" + path + "': cannot open");
  }
  FlightLog log;
  std::vector<FlightLogRow>& rows = log.rows;
  std::string line;
  int number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = "flight log '" + path + "' line " + std::to_string(number) + ": ";
    if (in.eof() && header) {
      log.dropped = "line " + std::to_string(number) + " (" + std::to_string(line.size()) +
                    " bytes without an end of line: a partial last row)";
      break;
    }
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    if (line.empty() || line[0] == '#') {
      continue;
    }
    if (!header) {
      if (line != kFlightLogHeader) {
        throw FlightLogError(where + "header must be '" + std::string(kFlightLogHeader) + "'");
      }
      header = true;
      continue;
    }
    double v[kColumns];
    std::stringstream fields(line);
    std::string field;
    int n = 0;
    while (std::getline(fields, field, ',')) {
      if (n == kColumns) {
        throw FlightLogError(where + "more than " + std::to_string(kColumns) + " fields");
      }
      const char* end = field.data() + field.size();
      const auto [ptr, ec] = std::from_chars(field.data(), end, v[n]);
      if (ec != std::errc() || ptr != end || !std::isfinite(v[n])) {
        throw FlightLogError(where + "field " + std::to_string(n + 1) + " '" + field +
                             "' is not a finite number");
      }
      ++n;
    }
    if (n != kColumns) {
      throw FlightLogError(where + std::to_string(n) + " fields, expected " +
                           std::to_string(kColumns));
    }
    FlightLogRow r;
    r.t = v[0];
    r.r_ned = Vec3(v[1], v[2], v[3]);
    r.v_ned = Vec3(v[4], v[5], v[6]);
    r.attitude = kinematics::Euler321<double>{v[9], v[8], v[7]};
    r.omega_body = Vec3(v[10], v[11], v[12]);
    r.controls = {v[13], v[14], v[15], v[16]};
    if (!rows.empty() && r.t <= rows.back().t) {
      throw FlightLogError(where + "t must increase");
    }
    rows.push_back(r);
  }
  if (!header) {
    throw FlightLogError("flight log '" + path + "': no header line");
  }
  if (rows.empty()) {
    throw FlightLogError("flight log '" + path + "': no rows" +
                         (log.dropped.empty() ? "" : ", " + log.dropped + " dropped"));
  }
  return log;
}

}  // namespace helix::sim
