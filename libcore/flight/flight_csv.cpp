#include "flight/flight_csv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>

namespace helix::flight {
namespace {

constexpr control::ControlMode kModes[] = {
    control::ControlMode::kIdle, control::ControlMode::kManual, control::ControlMode::kTrimHold,
    control::ControlMode::kTracking, control::ControlMode::kFailsafe};

std::vector<std::string> build_columns() {
  std::vector<std::string> c = {"t", "n", "e", "d", "n_goal", "e_goal", "d_goal"};
  for (const char* name : control::kOutputNames) c.emplace_back(name);
  for (const char* name : control::kOutputNames) c.push_back(std::string(name) + "_goal");
  for (const char* name : {"load_factor", "load_factor_goal", "a1", "b1", "theta0_mr", "theta0_tr",
                           "a1_goal", "b1_goal", "theta0_mr_goal", "theta0_tr_goal", "mode",
                           "scored", "complete", "estimate_error"})
    c.emplace_back(name);
  return c;
}

// The numbers of a sample, in column order (mode, scored and complete are written apart).
std::vector<double*> numbers_of(FlightSample& s) {
  std::vector<double*> v = {&s.t,          &s.r_ned.x(),  &s.r_ned.y(), &s.r_ned.z(),
                            &s.r_goal.x(), &s.r_goal.y(), &s.r_goal.z()};
  for (int i = 0; i < control::kOutputs; ++i) v.push_back(&s.y(i));
  for (int i = 0; i < control::kOutputs; ++i) v.push_back(&s.y_goal(i));
  for (double* p : {&s.load_factor, &s.load_factor_goal, &s.controls.a1, &s.controls.b1,
                    &s.controls.theta0_mr, &s.controls.theta0_tr, &s.controls_goal.a1,
                    &s.controls_goal.b1, &s.controls_goal.theta0_mr, &s.controls_goal.theta0_tr})
    v.push_back(p);
  return v;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

double parse_number(const std::string& cell, const std::string& where, const std::string& column) {
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (cell.empty() || *end != '\0' || !std::isfinite(v)) {
    throw FlightCsvError(where + ": column '" + column + "': not a finite number: '" + cell + "'");
  }
  return v;
}

}  // namespace

const std::vector<std::string>& flight_csv_columns() {
  static const std::vector<std::string> columns = build_columns();
  return columns;
}

std::string write_flight_csv(std::span<const FlightSample> samples, int decimation) {
  std::ostringstream out;
  const std::vector<std::string>& columns = flight_csv_columns();
  for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
  out << '\n' << std::setprecision(17);
  const std::size_t step = static_cast<std::size_t>(std::max(1, decimation));
  for (std::size_t k = 0; k < samples.size(); k += step) {
    FlightSample s = samples[k];
    bool first = true;
    for (const double* p : numbers_of(s)) {
      out << (first ? "" : ",") << *p;
      first = false;
    }
    out << ',' << control::to_string(s.mode) << ',' << (s.scored ? 1 : 0) << ','
        << (s.trajectory_complete ? 1 : 0) << ',' << s.estimate_error << '\n';
  }
  return out.str();
}

std::vector<FlightSample> parse_flight_csv(const std::string& text, const std::string& origin) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw FlightCsvError(origin + ": empty (no header line)");
  const std::vector<std::string>& columns = flight_csv_columns();
  if (split(line) != columns) {
    throw FlightCsvError(origin + ": line 1: the header is not the flight columns (" +
                         std::to_string(columns.size()) + " columns from 't' to '" +
                         columns.back() + "')");
  }
  std::vector<FlightSample> samples;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    const std::string where = origin + ": line " + std::to_string(number);
    if (cells.size() != columns.size()) {
      throw FlightCsvError(where + ": " + std::to_string(cells.size()) + " cells, expected " +
                           std::to_string(columns.size()));
    }
    FlightSample s;
    std::size_t c = 0;
    for (double* p : numbers_of(s)) {
      *p = parse_number(cells[c], where, columns[c]);
      ++c;
    }
    bool known = false;
    for (control::ControlMode m : kModes) {
      if (cells[c] == control::to_string(m)) {
        s.mode = m;
        known = true;
      }
    }
    if (!known) throw FlightCsvError(where + ": column 'mode': unknown mode '" + cells[c] + "'");
    for (bool* flag : {&s.scored, &s.trajectory_complete}) {
      ++c;
      if (cells[c] != "0" && cells[c] != "1") {
        throw FlightCsvError(where + ": column '" + columns[c] + "': expected 0 or 1, got '" +
                             cells[c] + "'");
      }
      *flag = cells[c] == "1";
    }
    ++c;
    s.estimate_error = parse_number(cells[c], where, columns[c]);
    if (!samples.empty() && !(s.t > samples.back().t)) {
      throw FlightCsvError(where + ": column 't': " + cells[0] + " is not after the previous row");
    }
    samples.push_back(s);
  }
  return samples;
}

}  // namespace helix::flight
