#include "sim/sim_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "config/yaml_fields.hpp"

namespace helix::sim {

namespace {

// The simulator configuration's fields: every key optional, unknown keys listed.
class Reader : public config::YamlFields<SimConfigError> {
 public:
  using YamlFields::YamlFields;

  YAML::Node parse(const std::string& text) const {
    return YamlFields::parse(text, "not valid YAML");
  }

  // Checks that `node` is a map with keys among `allowed`.
  void keys(const YAML::Node& node, const std::string& path, config::Keys allowed) const {
    if (!node.IsMap()) fail(path.empty() ? "(top level)" : path, "must be a mapping");
    reject_unknown_keys(node, path, allowed, config::UnknownKey::kNameAndAllowed);
  }

  template <class T>
  void read(const YAML::Node& parent, const std::string& path, const char* key, T* out) const {
    const YAML::Node node = parent[key];
    if (node) *out = as<T>(node, join(path, key), "wrong type");
  }

  void read_vec3(const YAML::Node& parent, const std::string& path, const char* key,
                 Vec3* out) const {
    const YAML::Node node = parent[key];
    if (!node) return;
    const std::string field = join(path, key);
    if (!node.IsSequence() || node.size() != 3) fail(field, "must be a list of 3 numbers");
    for (int i = 0; i < 3; ++i) {
      (*out)[i] = as<double>(node[i], field, "must be a list of 3 numbers");
    }
  }
};

void read_timing(const Reader& r, const YAML::Node& n, const std::string& p, SensorTiming* t) {
  r.read(n, p, "enabled", &t->enabled);
  r.read(n, p, "rate_hz", &t->rate_hz);
  r.read(n, p, "delay_steps", &t->delay_steps);
}

void read_noise(const Reader& r, const YAML::Node& parent, const std::string& path, const char* key,
                ScalarNoise* noise) {
  const YAML::Node n = parent[key];
  if (!n) return;
  const std::string p = Reader::join(path, key);
  r.keys(n, p, {"noise_sd", "bias", "bias_walk"});
  r.read(n, p, "noise_sd", &noise->noise_sd);
  r.read(n, p, "bias", &noise->bias);
  r.read(n, p, "bias_walk", &noise->bias_walk);
}

void read_noise(const Reader& r, const YAML::Node& parent, const std::string& path, const char* key,
                VectorNoise* noise) {
  const YAML::Node n = parent[key];
  if (!n) return;
  const std::string p = Reader::join(path, key);
  r.keys(n, p, {"noise_sd", "bias", "bias_walk"});
  r.read_vec3(n, p, "noise_sd", &noise->noise_sd);
  r.read_vec3(n, p, "bias", &noise->bias);
  r.read_vec3(n, p, "bias_walk", &noise->bias_walk);
}

const YAML::Node child(const Reader& r, const YAML::Node& parent, const std::string& path,
                       const char* key, config::Keys allowed) {
  const YAML::Node n = parent[key];
  if (n) r.keys(n, Reader::join(path, key), allowed);
  return n;
}

void read_sensors(const Reader& r, const YAML::Node& root, SensorsConfig* s) {
  const YAML::Node n = child(r, root, "", "sensors", {"imu", "gnss", "heading", "air_data"});
  if (!n) return;
  if (const YAML::Node imu =
          child(r, n, "sensors", "imu",
                {"enabled", "rate_hz", "delay_steps", "specific_force", "angular_rate"})) {
    read_timing(r, imu, "sensors.imu", &s->imu.timing);
    read_noise(r, imu, "sensors.imu", "specific_force", &s->imu.specific_force);
    read_noise(r, imu, "sensors.imu", "angular_rate", &s->imu.angular_rate);
  }
  if (const YAML::Node gnss = child(
          r, n, "sensors", "gnss", {"enabled", "rate_hz", "delay_steps", "position", "velocity"})) {
    read_timing(r, gnss, "sensors.gnss", &s->gnss.timing);
    read_noise(r, gnss, "sensors.gnss", "position", &s->gnss.position);
    read_noise(r, gnss, "sensors.gnss", "velocity", &s->gnss.velocity);
  }
  if (const YAML::Node h =
          child(r, n, "sensors", "heading", {"enabled", "rate_hz", "delay_steps", "heading"})) {
    read_timing(r, h, "sensors.heading", &s->heading.timing);
    read_noise(r, h, "sensors.heading", "heading", &s->heading.heading);
  }
  if (const YAML::Node a = child(r, n, "sensors", "air_data",
                                 {"enabled", "rate_hz", "delay_steps", "airspeed", "altitude"})) {
    read_timing(r, a, "sensors.air_data", &s->air_data.timing);
    read_noise(r, a, "sensors.air_data", "airspeed", &s->air_data.airspeed);
    read_noise(r, a, "sensors.air_data", "altitude", &s->air_data.altitude);
  }
}

void read_faults(const Reader& r, const YAML::Node& root, SensorFaults* f) {
  const YAML::Node n =
      child(r, root, "", "faults", {"gnss_outage", "gnss_jump", "gnss_offset", "imu_freeze"});
  if (!n) return;
  if (const YAML::Node o = child(r, n, "faults", "gnss_outage", {"start", "duration"})) {
    r.read(o, "faults.gnss_outage", "start", &f->gnss_outage_start);
    r.read(o, "faults.gnss_outage", "duration", &f->gnss_outage_duration);
  }
  if (const YAML::Node j = child(r, n, "faults", "gnss_jump", {"time", "offset"})) {
    r.read(j, "faults.gnss_jump", "time", &f->gnss_jump_time);
    r.read_vec3(j, "faults.gnss_jump", "offset", &f->gnss_jump);
  }
  if (const YAML::Node j = child(r, n, "faults", "gnss_offset", {"time", "offset"})) {
    r.read(j, "faults.gnss_offset", "time", &f->gnss_offset_time);
    r.read_vec3(j, "faults.gnss_offset", "offset", &f->gnss_offset);
  }
  if (const YAML::Node o = child(r, n, "faults", "imu_freeze", {"start", "duration"})) {
    r.read(o, "faults.imu_freeze", "start", &f->imu_freeze_start);
    r.read(o, "faults.imu_freeze", "duration", &f->imu_freeze_duration);
  }
}

void read_integrator(const Reader& r, const YAML::Node& root, IntegratorConfig* c) {
  const YAML::Node n = child(r, root, "", "integrator",
                             {"method", "relative_tolerance", "abs_tol", "max_internal_steps",
                              "rk4_substeps", "reinit_on_input_change"});
  if (!n) return;
  if (n["method"]) {
    std::string method;
    r.read(n, "integrator", "method", &method);
    if (method == "cvode_bdf") {
      c->method = IntegratorMethod::kCvodeBdf;
    } else if (method == "cvode_adams") {
      c->method = IntegratorMethod::kCvodeAdams;
    } else if (method == "rk4") {
      c->method = IntegratorMethod::kRk4;
    } else {
      r.fail("integrator.method", "'" + method + "' is not one of cvode_bdf, cvode_adams, rk4");
    }
  }
  r.read(n, "integrator", "relative_tolerance", &c->relative_tolerance);
  r.read(n, "integrator", "max_internal_steps", &c->max_internal_steps);
  r.read(n, "integrator", "rk4_substeps", &c->rk4_substeps);
  r.read(n, "integrator", "reinit_on_input_change", &c->reinit_on_input_change);
  if (const YAML::Node a =
          child(r, n, "integrator", "abs_tol", {"velocity", "rate", "angle", "position"})) {
    r.read(a, "integrator.abs_tol", "velocity", &c->abs_tol_velocity);
    r.read(a, "integrator.abs_tol", "rate", &c->abs_tol_rate);
    r.read(a, "integrator.abs_tol", "angle", &c->abs_tol_angle);
    r.read(a, "integrator.abs_tol", "position", &c->abs_tol_position);
  }
}

void read_actuators(const Reader& r, const YAML::Node& root, ActuatorConfig* c) {
  const YAML::Node n =
      child(r, root, "", "actuators", {"delay_steps", "a1", "b1", "theta0_mr", "theta0_tr"});
  if (!n) return;
  r.read(n, "actuators", "delay_steps", &c->delay_steps);
  for (int i = 0; i < 4; ++i) {
    if (const YAML::Node s =
            child(r, n, "actuators", kChannelNames[i], {"time_constant", "rate_limit"})) {
      const std::string p = std::string("actuators.") + kChannelNames[i];
      r.read(s, p, "time_constant", &c->servo[i].time_constant);
      r.read(s, p, "rate_limit", &c->servo[i].rate_limit);
    }
  }
}

void check(const std::string& origin, bool ok, const std::string& field, const std::string& what) {
  if (!ok) throw SimConfigError(origin + ": " + field + ": " + what);
}

void check_timing(const std::string& origin, const SensorTiming& t, double step,
                  const std::string& path) {
  check(origin, std::isfinite(t.rate_hz) && t.rate_hz > 0.0, path + ".rate_hz", "must be > 0");
  check(origin, period_steps(t.rate_hz, step) > 0, path + ".rate_hz",
        "must divide the control rate (a whole number of control steps per sample)");
  check(origin, t.delay_steps >= 0 && t.delay_steps <= 10000, path + ".delay_steps",
        "must be in [0, 10000]");
}

void check_noise(const std::string& origin, const ScalarNoise& n, const std::string& path) {
  check(origin, std::isfinite(n.noise_sd) && n.noise_sd >= 0.0, path + ".noise_sd", "must be >= 0");
  check(origin, std::isfinite(n.bias), path + ".bias", "must be finite");
  check(origin, std::isfinite(n.bias_walk) && n.bias_walk >= 0.0, path + ".bias_walk",
        "must be >= 0");
}

void check_noise(const std::string& origin, const VectorNoise& n, const std::string& path) {
  for (int i = 0; i < 3; ++i) {
    check_noise(origin, ScalarNoise{n.noise_sd[i], n.bias[i], n.bias_walk[i]}, path);
  }
}

}  // namespace

void validate(const SimConfig& c, const std::string& o) {
  check(o,
        std::isfinite(c.control_rate_hz) && c.control_rate_hz > 0.0 && c.control_rate_hz <= 10000.0,
        "control_rate_hz", "must be in (0, 10000]");
  const double step = 1.0 / c.control_rate_hz;
  const IntegratorConfig& i = c.integrator;
  check(o, i.relative_tolerance > 0.0 && i.relative_tolerance < 1e-2,
        "integrator.relative_tolerance", "must be in (0, 1e-2)");
  check(o, i.abs_tol_velocity > 0.0, "integrator.abs_tol.velocity", "must be > 0");
  check(o, i.abs_tol_rate > 0.0, "integrator.abs_tol.rate", "must be > 0");
  check(o, i.abs_tol_angle > 0.0, "integrator.abs_tol.angle", "must be > 0");
  check(o, i.abs_tol_position > 0.0, "integrator.abs_tol.position", "must be > 0");
  check(o, i.max_internal_steps >= 10, "integrator.max_internal_steps", "must be >= 10");
  check(o, i.rk4_substeps >= 1 && i.rk4_substeps <= 10000, "integrator.rk4_substeps",
        "must be in [1, 10000]");
  check(o, c.actuators.delay_steps >= 0 && c.actuators.delay_steps <= 10000,
        "actuators.delay_steps", "must be in [0, 10000]");
  for (int k = 0; k < 4; ++k) {
    const std::string p = std::string("actuators.") + kChannelNames[k];
    const ServoConfig& s = c.actuators.servo[k];
    check(o, std::isfinite(s.time_constant) && s.time_constant >= 0.0, p + ".time_constant",
          "must be >= 0 (0 = no lag)");
    check(o, std::isfinite(s.rate_limit) && s.rate_limit >= 0.0, p + ".rate_limit",
          "must be >= 0 (0 = no limit)");
  }
  check_timing(o, c.sensors.imu.timing, step, "sensors.imu");
  check_noise(o, c.sensors.imu.specific_force, "sensors.imu.specific_force");
  check_noise(o, c.sensors.imu.angular_rate, "sensors.imu.angular_rate");
  check_timing(o, c.sensors.gnss.timing, step, "sensors.gnss");
  check_noise(o, c.sensors.gnss.position, "sensors.gnss.position");
  check_noise(o, c.sensors.gnss.velocity, "sensors.gnss.velocity");
  check_timing(o, c.sensors.heading.timing, step, "sensors.heading");
  check_noise(o, c.sensors.heading.heading, "sensors.heading.heading");
  check_timing(o, c.sensors.air_data.timing, step, "sensors.air_data");
  check_noise(o, c.sensors.air_data.airspeed, "sensors.air_data.airspeed");
  check_noise(o, c.sensors.air_data.altitude, "sensors.air_data.altitude");
  const TurbulenceConfig& t = c.turbulence;
  check(o, std::isfinite(t.wind_speed_6m) && t.wind_speed_6m >= 0.0, "turbulence.wind_speed_6m",
        "must be >= 0");
  check(o, valid_probability_of_exceedance(t.probability_of_exceedance),
        "turbulence.probability_of_exceedance", "must be one of 2e-1, 1e-1, 1e-2, ..., 1e-6");
  check(o, std::isfinite(t.min_airspeed) && t.min_airspeed > 0.0, "turbulence.min_airspeed",
        "must be > 0");
  check(o, c.wind_ned.allFinite(), "wind_ned", "must be finite");
  const SensorFaults& f = c.sensors.faults;
  check(o, std::isfinite(f.gnss_outage_start), "faults.gnss_outage.start", "must be finite");
  check(o, std::isfinite(f.gnss_outage_duration) && f.gnss_outage_duration >= 0.0,
        "faults.gnss_outage.duration", "must be >= 0 (0 = none)");
  check(o, std::isfinite(f.gnss_jump_time), "faults.gnss_jump.time", "must be finite");
  check(o, f.gnss_jump.allFinite(), "faults.gnss_jump.offset", "must be finite");
  check(o, std::isfinite(f.gnss_offset_time), "faults.gnss_offset.time", "must be finite");
  check(o, f.gnss_offset.allFinite(), "faults.gnss_offset.offset", "must be finite");
  check(o, std::isfinite(f.imu_freeze_start), "faults.imu_freeze.start", "must be finite");
  check(o, std::isfinite(f.imu_freeze_duration) && f.imu_freeze_duration >= 0.0,
        "faults.imu_freeze.duration", "must be >= 0 (0 = none)");
  check(o, std::isfinite(c.environment.gravity) && c.environment.gravity > 0.0,
        "environment.gravity", "must be > 0");
  check(o, std::isfinite(c.environment.temperature_offset), "environment.temperature_offset",
        "must be finite");
}

SimConfig ideal_config() {
  SimConfig c;
  c.actuators.delay_steps = 0;
  for (ServoConfig& s : c.actuators.servo) s = ServoConfig{0.0, 0.0};
  const auto quiet = [&](SensorTiming* t) {
    t->rate_hz = c.control_rate_hz;
    t->delay_steps = 0;
  };
  quiet(&c.sensors.imu.timing);
  quiet(&c.sensors.gnss.timing);
  quiet(&c.sensors.heading.timing);
  quiet(&c.sensors.air_data.timing);
  c.sensors.imu.specific_force = VectorNoise{};
  c.sensors.imu.angular_rate = VectorNoise{};
  c.sensors.gnss.position = VectorNoise{};
  c.sensors.gnss.velocity = VectorNoise{};
  c.sensors.heading.heading = ScalarNoise{};
  c.sensors.air_data.airspeed = ScalarNoise{};
  c.sensors.air_data.altitude = ScalarNoise{};
  c.turbulence.enabled = false;
  c.wind_ned = Vec3::Zero();
  return c;
}

SimConfig parse_sim_config(const std::string& text, const std::string& origin) {
  const Reader r(origin);
  const YAML::Node root = r.parse(text);
  SimConfig c;
  if (root.IsNull()) return c;
  r.keys(root, "",
         {"control_rate_hz", "seed", "integrator", "actuators", "sensors", "turbulence", "wind_ned",
          "environment", "faults"});
  r.read(root, "", "control_rate_hz", &c.control_rate_hz);
  r.read(root, "", "seed", &c.seed);
  read_integrator(r, root, &c.integrator);
  read_actuators(r, root, &c.actuators);
  read_sensors(r, root, &c.sensors);
  read_faults(r, root, &c.sensors.faults);
  if (const YAML::Node t =
          child(r, root, "", "turbulence",
                {"enabled", "wind_speed_6m", "probability_of_exceedance", "min_airspeed"})) {
    r.read(t, "turbulence", "enabled", &c.turbulence.enabled);
    r.read(t, "turbulence", "wind_speed_6m", &c.turbulence.wind_speed_6m);
    r.read(t, "turbulence", "probability_of_exceedance", &c.turbulence.probability_of_exceedance);
    r.read(t, "turbulence", "min_airspeed", &c.turbulence.min_airspeed);
  }
  r.read_vec3(root, "", "wind_ned", &c.wind_ned);
  if (const YAML::Node e = child(r, root, "", "environment", {"gravity", "temperature_offset"})) {
    r.read(e, "environment", "gravity", &c.environment.gravity);
    r.read(e, "environment", "temperature_offset", &c.environment.temperature_offset);
  }
  validate(c, origin);
  return c;
}

SimConfig load_sim_config(const std::string& path) {
  return parse_sim_config(config::read_text_file<SimConfigError>(path, "cannot open"), path);
}

}  // namespace helix::sim
