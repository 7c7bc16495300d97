// A flight's samples as CSV (docs/experiment.md, "Flight files"): one header line, one row per
// sample, SI units and radians. `helix controller fly --trace` and `helix record export` write
// it; the report reads it back and computes the figures with measure_flight.
#pragma once

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "flight/flight_sample.hpp"

namespace helix::flight {

struct FlightCsvError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The header line's column names, in order.
const std::vector<std::string>& flight_csv_columns();

// Every `decimation`-th sample (1: all) as CSV text with the header; doubles to 17 digits (read
// back bit for bit).
std::string write_flight_csv(std::span<const FlightSample> samples, int decimation = 1);

// The samples of CSV `text` (`origin` names it in errors: "<origin>: line 12: column 'e': not a
// number"). The header must hold every column; unknown columns are refused.
std::vector<FlightSample> parse_flight_csv(const std::string& text, const std::string& origin);

}  // namespace helix::flight
