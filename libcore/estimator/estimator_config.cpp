#include "estimator/estimator_config.hpp"

#include <yaml-cpp/yaml.h>

#include "config/yaml_fields.hpp"

#include <cmath>
#include <variant>
#include <vector>

namespace helix::estimator {

namespace {

void check(const std::string& origin, bool ok, const std::string& field, const std::string& what) {
  if (!ok) {
    throw EstimatorConfigError(origin + ": " + field + ": " + what);
  }
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }
bool non_negative(double v) { return std::isfinite(v) && v >= 0.0; }
bool positive(const Vec3& v) { return v.allFinite() && v.minCoeff() > 0.0; }
bool non_negative(const Vec3& v) { return v.allFinite() && v.minCoeff() >= 0.0; }

// Every YAML key: its dotted path, the field it sets and the range every value of it must be in
// (the table is the schema; the ranges that depend on other fields are checked in validate()).
using Target = std::variant<double*, Vec3*, int*, bool*, std::string*>;
enum class Rule { kAny, kPositive, kNonNegative };
struct Field {
  const char* path;
  Target target;
  Rule rule = Rule::kAny;
};

std::vector<Field> fields(EstimatorConfig& c) {
  return {
      {"vehicle_id", &c.vehicle_id},
      {"gravity", &c.gravity, Rule::kPositive},
      {"delay_max", &c.delay_max},
      {"delayed_fusion", &c.delayed_fusion},
      {"imu.rate_hz", &c.imu.rate_hz},
      {"imu.specific_force_sd", &c.imu.specific_force_sd, Rule::kPositive},
      {"imu.angular_rate_sd", &c.imu.angular_rate_sd, Rule::kPositive},
      {"imu.sample_change_factor", &c.imu.sample_change_factor},
      {"imu.accel_bias_sd", &c.imu.accel_bias_sd, Rule::kPositive},
      {"imu.gyro_bias_sd", &c.imu.gyro_bias_sd, Rule::kPositive},
      {"imu.accel_bias_walk", &c.imu.accel_bias_walk, Rule::kNonNegative},
      {"imu.gyro_bias_walk", &c.imu.gyro_bias_walk, Rule::kNonNegative},
      {"imu.stale_periods", &c.imu.stale_periods},
      {"imu.max_gap", &c.imu.max_gap},
      {"imu.frozen_samples", &c.imu.frozen_samples},
      {"imu.max_angular_rate", &c.imu.max_angular_rate, Rule::kPositive},
      {"imu.max_specific_force", &c.imu.max_specific_force, Rule::kPositive},
      {"gnss.position_sd", &c.gnss.position_sd, Rule::kPositive},
      {"gnss.velocity_sd", &c.gnss.velocity_sd, Rule::kPositive},
      {"gnss.min_position_sd", &c.gnss.min_position_sd, Rule::kPositive},
      {"gnss.min_velocity_sd", &c.gnss.min_velocity_sd, Rule::kPositive},
      {"gnss.position_walk", &c.gnss.position_walk, Rule::kNonNegative},
      {"gnss.position_bias_sd", &c.gnss.position_bias_sd, Rule::kNonNegative},
      {"gnss.antenna_body", &c.gnss.antenna_body},
      {"gnss.position_gate", &c.gnss.position_gate, Rule::kPositive},
      {"gnss.velocity_gate", &c.gnss.velocity_gate, Rule::kPositive},
      {"gnss.timeout", &c.gnss.timeout, Rule::kPositive},
      {"gnss.reset_after", &c.gnss.reset_after, Rule::kPositive},
      {"gnss.max_position", &c.gnss.max_position, Rule::kPositive},
      {"gnss.max_velocity", &c.gnss.max_velocity, Rule::kPositive},
      {"heading.sd", &c.heading.sd, Rule::kPositive},
      {"heading.min_sd", &c.heading.min_sd, Rule::kPositive},
      {"heading.bias_sd", &c.heading.bias_sd, Rule::kPositive},
      {"heading.bias_walk", &c.heading.bias_walk, Rule::kNonNegative},
      {"heading.gate", &c.heading.gate, Rule::kPositive},
      {"heading.timeout", &c.heading.timeout, Rule::kPositive},
      {"air_data.airspeed_sd", &c.air_data.airspeed_sd, Rule::kPositive},
      {"air_data.baro_sd", &c.air_data.baro_sd, Rule::kPositive},
      {"air_data.baro_bias_sd", &c.air_data.baro_bias_sd, Rule::kPositive},
      {"air_data.baro_bias_walk", &c.air_data.baro_bias_walk, Rule::kNonNegative},
      {"air_data.airspeed_gate", &c.air_data.airspeed_gate, Rule::kPositive},
      {"air_data.baro_gate", &c.air_data.baro_gate, Rule::kPositive},
      {"air_data.min_airspeed", &c.air_data.min_airspeed, Rule::kPositive},
      {"air_data.max_airspeed", &c.air_data.max_airspeed},
      {"air_data.min_altitude", &c.air_data.min_altitude},
      {"air_data.max_altitude", &c.air_data.max_altitude},
      {"air_data.timeout", &c.air_data.timeout, Rule::kPositive},
      {"wind.sd", &c.wind.sd, Rule::kPositive},
      {"wind.correlation_time", &c.wind.correlation_time},
      {"init.tilt_sd", &c.init.tilt_sd},
      {"init.max_sample_age", &c.init.max_sample_age, Rule::kPositive},
      {"status.ok_position_sd", &c.status.ok_position_sd},
      {"status.fail_position_sd", &c.status.fail_position_sd},
      {"status.ok_velocity_sd", &c.status.ok_velocity_sd},
      {"status.fail_velocity_sd", &c.status.fail_velocity_sd},
      {"status.ok_attitude_sd", &c.status.ok_attitude_sd},
      {"status.fail_attitude_sd", &c.status.fail_attitude_sd},
  };
}

// The keys the table allows directly under `prefix` ("" = top level).
std::string allowed_keys(const std::vector<Field>& table, const std::string& prefix) {
  std::string list;
  for (const Field& f : table) {
    const std::string path = f.path;
    if (path.compare(0, prefix.size(), prefix) != 0) {
      continue;
    }
    const std::string key =
        path.substr(prefix.size(), path.find('.', prefix.size()) - prefix.size());
    if (list.find(key) == std::string::npos) {
      list += (list.empty() ? "" : ", ") + key;
    }
  }
  return list;
}

void read_leaf(const std::string& origin, const std::string& path, const YAML::Node& node,
               const Target& target) {
  try {
    if (auto* d = std::get_if<double*>(&target)) {
      **d = node.as<double>();
    } else if (auto* v = std::get_if<Vec3*>(&target)) {
      check(origin, node.IsSequence() && node.size() == 3, path, "must be a list of 3 numbers");
      for (int i = 0; i < 3; ++i) {
        (**v)[i] = node[i].as<double>();
      }
    } else if (auto* n = std::get_if<int*>(&target)) {
      **n = node.as<int>();
    } else if (auto* b = std::get_if<bool*>(&target)) {
      **b = node.as<bool>();
    } else if (auto* s = std::get_if<std::string*>(&target)) {
      **s = node.as<std::string>();
    }
  } catch (const YAML::Exception&) {
    check(origin, false, path, "wrong type");
  }
}

void read_map(const std::string& origin, const YAML::Node& node, const std::string& prefix,
              const std::vector<Field>& table) {
  check(origin, node.IsMap(), prefix.empty() ? "(top level)" : prefix.substr(0, prefix.size() - 1),
        "must be a mapping");
  for (const auto& entry : node) {
    const std::string path = prefix + entry.first.as<std::string>();
    const Field* leaf = nullptr;
    bool parent = false;
    for (const Field& f : table) {
      leaf = path == f.path ? &f : leaf;
      parent = parent || std::string(f.path).compare(0, path.size() + 1, path + ".") == 0;
    }
    if (leaf != nullptr) {
      read_leaf(origin, path, entry.second, leaf->target);
    } else if (parent) {
      read_map(origin, entry.second, path + ".", table);
    } else {
      check(origin, false, path,
            "unknown key (expected one of: " + allowed_keys(table, prefix) + ")");
    }
  }
}

// The field's range of the table: finite and > 0, or finite and >= 0 (a vector: every entry).
void check_rule(const std::string& origin, const Field& f) {
  if (f.rule == Rule::kAny) {
    return;
  }
  const bool strict = f.rule == Rule::kPositive;
  bool ok = true;
  if (const auto* d = std::get_if<double*>(&f.target)) {
    ok = strict ? positive(**d) : non_negative(**d);
  } else if (const auto* v = std::get_if<Vec3*>(&f.target)) {
    ok = strict ? positive(**v) : non_negative(**v);
  }
  check(origin, ok, f.path, strict ? "must be > 0" : "must be >= 0");
}

}  // namespace

void validate(const EstimatorConfig& c, const std::string& o) {
  EstimatorConfig copy = c;  // the table points into a config; this one is only read
  for (const Field& f : fields(copy)) {
    check_rule(o, f);
  }
  check(o, !c.vehicle_id.empty() && c.vehicle_id.size() <= 64, "vehicle_id",
        "must be 1..64 characters");
  check(o, positive(c.delay_max) && c.delay_max <= 2.0, "delay_max", "must be in (0, 2] s");
  const ImuModel& i = c.imu;
  check(o, positive(i.rate_hz) && i.rate_hz <= 2000.0, "imu.rate_hz", "must be in (0, 2000]");
  check(o, non_negative(i.sample_change_factor) && i.sample_change_factor <= 10.0,
        "imu.sample_change_factor", "must be in [0, 10]");
  check(o, std::isfinite(i.stale_periods) && i.stale_periods > 1.0, "imu.stale_periods",
        "must be > 1");
  check(o, positive(i.max_gap) && i.max_gap >= i.stale_periods / i.rate_hz, "imu.max_gap",
        "must be >= imu.stale_periods / imu.rate_hz");
  check(o, i.frozen_samples >= 0, "imu.frozen_samples", "must be >= 0 (0 = off)");
  const GnssModel& g = c.gnss;
  check(o, g.antenna_body.allFinite() && g.antenna_body.norm() < 20.0, "gnss.antenna_body",
        "must be finite and within 20 m of the CG");
  const AirDataModel& a = c.air_data;
  check(o, positive(a.max_airspeed) && a.max_airspeed > a.min_airspeed, "air_data.max_airspeed",
        "must be > air_data.min_airspeed");
  check(o,
        std::isfinite(a.min_altitude) && std::isfinite(a.max_altitude) &&
            a.max_altitude > a.min_altitude,
        "air_data.max_altitude", "must be finite and > air_data.min_altitude");
  check(o, non_negative(c.wind.correlation_time), "wind.correlation_time",
        "must be >= 0 (0 = random walk)");
  check(o, positive(c.init.tilt_sd) && c.init.tilt_sd < 1.0, "init.tilt_sd",
        "must be in (0, 1) rad");
  const StatusThresholds& s = c.status;
  check(o, positive(s.ok_position_sd) && s.fail_position_sd > s.ok_position_sd,
        "status.fail_position_sd", "must be > status.ok_position_sd > 0");
  check(o, positive(s.ok_velocity_sd) && s.fail_velocity_sd > s.ok_velocity_sd,
        "status.fail_velocity_sd", "must be > status.ok_velocity_sd > 0");
  check(o, positive(s.ok_attitude_sd) && s.fail_attitude_sd > s.ok_attitude_sd,
        "status.fail_attitude_sd", "must be > status.ok_attitude_sd > 0");
}

EstimatorConfig parse_estimator_config(const std::string& yaml_text, const std::string& origin) {
  EstimatorConfig c;
  const YAML::Node root =
      config::YamlFields<EstimatorConfigError>(origin).parse(yaml_text, "not valid YAML");
  if (root && !root.IsNull()) {
    read_map(origin, root, "", fields(c));
  }
  validate(c, origin);
  return c;
}

EstimatorConfig load_estimator_config(const std::string& path) {
  return parse_estimator_config(
      config::read_text_file<EstimatorConfigError>(path, "cannot open the estimator configuration"),
      path);
}

}  // namespace helix::estimator
