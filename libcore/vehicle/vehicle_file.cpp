// Vehicle data-file loader: YAML -> VehicleParams with unit conversion and validation.
#include "vehicle/vehicle_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string_view>
#include <vector>

#include "config/yaml_fields.hpp"

namespace helix::vehicle {
namespace {

constexpr double kDeg = kPi / 180.0;

enum class Kind {
  kMass,
  kLength,
  kArea,
  kInertia,
  kAngle,
  kRate,
  kPower,
  kSpring,
  kSlope,
  kCount,
  kNone
};

const std::map<std::string, double>& units_of(Kind kind) {
  static const std::map<Kind, std::map<std::string, double>> table = {
      {Kind::kMass, {{"kg", 1.0}, {"lb", 0.45359237}, {"slug", 14.59390294}}},
      {Kind::kLength, {{"m", 1.0}, {"ft", 0.3048}, {"in", 0.0254}}},
      {Kind::kArea, {{"m^2", 1.0}, {"ft^2", 0.09290304}}},
      {Kind::kInertia, {{"kg*m^2", 1.0}, {"slug*ft^2", 1.3558179483}}},
      {Kind::kAngle, {{"rad", 1.0}, {"deg", kDeg}}},
      {Kind::kRate, {{"rad/s", 1.0}, {"rpm", 2.0 * kPi / 60.0}}},
      {Kind::kPower, {{"W", 1.0}, {"kW", 1000.0}, {"hp", 745.69987158}}},
      {Kind::kSpring, {{"N*m/rad", 1.0}, {"ft*lb/rad", 1.3558179483}}},
      {Kind::kSlope, {{"1/rad", 1.0}}},
      {Kind::kCount, {{"-", 1.0}}},
      {Kind::kNone, {{"-", 1.0}}},
  };
  return table.at(kind);
}

std::string unit_list(Kind kind) {
  std::string s;
  for (const auto& [name, factor] : units_of(kind)) s += (s.empty() ? "" : ", ") + name;
  return s;
}

// The vehicle file's fields: every key required, every quantity {value, unit, source}.
class Reader : public config::YamlFields<VehicleFileError> {
 public:
  using YamlFields::YamlFields;

  YAML::Node parse(const std::string& text) const {
    return YamlFields::parse(text, "YAML syntax error");
  }

  // The child map `key` of `node`, which must hold exactly the keys `allowed`.
  YAML::Node section(const YAML::Node& node, const std::string& path, const std::string& key,
                     config::Keys allowed) const {
    const std::string p = join(path, key);
    const YAML::Node child = node[key];
    if (!child) fail(p, "missing field");
    if (!child.IsMap()) fail(p, "expected a map");
    check_keys(child, p, allowed);
    return child;
  }

  void check_keys(const YAML::Node& node, const std::string& path, config::Keys allowed) const {
    reject_unknown_keys(node, path, allowed);
    for (const std::string_view k : allowed) {
      if (!node[std::string(k)]) fail(join(path, k), "missing field");
    }
  }

  // A quantity {value, unit, source}: value converted to SI.
  double scalar(const YAML::Node& node, const std::string& path, const std::string& key,
                Kind kind) const {
    const std::string p = join(path, key);
    const YAML::Node q = quantity(node, p, key);
    return to_double(q["value"], p + ".value") * factor(q, p, kind);
  }

  std::vector<double> list(const YAML::Node& node, const std::string& path, const std::string& key,
                           Kind kind) const {
    const std::string p = join(path, key);
    const YAML::Node q = quantity(node, p, key);
    const YAML::Node v = q["value"];
    if (!v.IsSequence()) fail(p + ".value", "expected a list");
    const double f = factor(q, p, kind);
    std::vector<double> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
      out.push_back(to_double(v[i], at(p + ".value", i)) * f);
    }
    return out;
  }

  Eigen::Vector3d vec3(const YAML::Node& node, const std::string& path, const std::string& key,
                       Kind kind) const {
    const std::vector<double> v = list(node, path, key, kind);
    if (v.size() != 3) fail(join(path, key), "expected 3 components (x fwd, y right, z down)");
    return Eigen::Vector3d(v[0], v[1], v[2]);
  }

  int count(const YAML::Node& node, const std::string& path, const std::string& key) const {
    const double v = scalar(node, path, key, Kind::kCount);
    if (v < 1.0 || v != std::floor(v)) fail(join(path, key), "must be a positive whole number");
    return static_cast<int>(v);
  }

  double positive(const YAML::Node& node, const std::string& path, const std::string& key,
                  Kind kind) const {
    const double v = scalar(node, path, key, kind);
    if (!(v > 0.0)) fail(join(path, key), "must be positive, got " + fmt(v));
    return v;
  }

  double non_negative(const YAML::Node& node, const std::string& path, const std::string& key,
                      Kind kind) const {
    const double v = scalar(node, path, key, kind);
    if (!(v >= 0.0)) fail(join(path, key), "must not be negative, got " + fmt(v));
    return v;
  }

  static std::string fmt(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }

 private:
  YAML::Node quantity(const YAML::Node& node, const std::string& p, const std::string& key) const {
    const YAML::Node q = node[key];
    if (!q) fail(p, "missing field");
    if (!q.IsMap()) fail(p, "expected {value, unit, source}");
    check_keys(q, p, {"value", "unit", "source"});
    if (text(q["source"], p + ".source").empty()) fail(p + ".source", "empty source");
    return q;
  }

  double factor(const YAML::Node& q, const std::string& p, Kind kind) const {
    const std::string unit = text(q["unit"], p + ".unit");
    const auto& units = units_of(kind);
    const auto it = units.find(unit);
    if (it == units.end()) {
      fail(p + ".unit",
           "unit '" + unit + "' not accepted (expected one of: " + unit_list(kind) + ")");
    }
    return it->second;
  }

  double to_double(const YAML::Node& v, const std::string& p) const {
    const double d = as<double>(v, p, "not a number");
    if (!std::isfinite(d)) fail(p, "not a finite number");
    return d;
  }
};

Table make_table(const Reader& rd, const std::string& path, const std::vector<double>& x,
                 const std::vector<double>& y, bool cubic, double corner = 0.0) {
  if (x.size() != y.size()) {
    rd.fail(path, "table has " + std::to_string(y.size()) + " values for " +
                      std::to_string(x.size()) + " breakpoints");
  }
  if (x.size() < 2 || x.size() > kMaxTablePoints) {
    rd.fail(path, "table needs 2.." + std::to_string(kMaxTablePoints) + " points");
  }
  Table t;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (i > 0 && !(x[i] > x[i - 1])) rd.fail(path, "breakpoints must increase strictly");
    t.x[i] = x[i];
    t.y[i] = y[i];
  }
  t.size = x.size();
  t.finalize(cubic, corner);
  return t;
}

// Full-range coefficient on a 3 deg grid: the small-angle table inside its range, blended (C1
// ramp over 45 deg)
// to the large-angle form beyond it; |angle| > 90 deg mirrored (flow from behind, assumed).
template <class Large>
Table full_range(const Table& small, double half_range, Large large) {
  Table t;
  const double step = 3.0 * kDeg;
  const int n = static_cast<int>(std::lround(2.0 * half_range / step)) + 1;
  const double lo = small.x[0];
  const double hi = small.x[small.size - 1];
  const double ramp = 45.0 * kDeg;
  for (int i = 0; i < n; ++i) {
    const double a = -half_range + i * step;
    double m = a;
    if (std::abs(a) > 0.5 * kPi) m = std::copysign(kPi - std::abs(a), a);
    double value = small(m);
    if (m > hi || m < lo) {
      const double beyond = m > hi ? m - hi : lo - m;
      const double w = smoothstep(beyond / ramp);
      value = (1.0 - w) * value + w * large(m);
    }
    t.x[static_cast<std::size_t>(i)] = a;
    t.y[static_cast<std::size_t>(i)] = value;
  }
  t.size = static_cast<std::size_t>(n);
  t.finalize(true);
  return t;
}

void read_mass(const Reader& rd, const YAML::Node& root, VehicleParams& p) {
  p.mass = rd.positive(root, "", "mass", Kind::kMass);
  const YAML::Node in = rd.section(root, "", "inertia", {"ixx", "iyy", "izz", "ixz"});
  const double ixx = rd.positive(in, "inertia", "ixx", Kind::kInertia);
  const double iyy = rd.positive(in, "inertia", "iyy", Kind::kInertia);
  const double izz = rd.positive(in, "inertia", "izz", Kind::kInertia);
  const double ixz = rd.scalar(in, "inertia", "ixz", Kind::kInertia);
  if (ixz * ixz >= ixx * izz) rd.fail("inertia.ixz", "inertia tensor not positive definite");
  p.set_inertia(ixx, iyy, izz, ixz);
}

// The blade and flap properties the main and the tail rotor files share.
template <class Rotor>
void read_blades(const Reader& rd, const YAML::Node& n, const std::string& s, Rotor& r) {
  r.blades = rd.count(n, s, "blades");
  r.radius = rd.positive(n, s, "radius", Kind::kLength);
  r.chord = rd.positive(n, s, "chord", Kind::kLength);
  r.lift_slope = rd.positive(n, s, "lift_slope", Kind::kSlope);
  r.twist = rd.scalar(n, s, "twist", Kind::kAngle);
  r.delta0 = rd.positive(n, s, "delta0", Kind::kNone);
  r.delta2 = rd.non_negative(n, s, "delta2", Kind::kNone);
  r.flap_inertia = rd.positive(n, s, "flap_inertia", Kind::kInertia);
  r.flap_spring = rd.non_negative(n, s, "flap_spring", Kind::kSpring);
}

void read_main_rotor(const Reader& rd, const YAML::Node& root, MainRotorParams& m) {
  const std::string s = "main_rotor";
  const YAML::Node n =
      rd.section(root, "", s,
                 {"blades", "radius", "chord", "omega", "lift_slope", "twist", "delta0", "delta2",
                  "flap_inertia", "flap_spring", "hinge_offset", "shaft_tilt", "hub_position"});
  read_blades(rd, n, s, m);
  m.omega = rd.positive(n, s, "omega", Kind::kRate);
  m.hinge_offset = rd.non_negative(n, s, "hinge_offset", Kind::kLength);
  if (m.hinge_offset >= 0.5 * m.radius) rd.fail(s + ".hinge_offset", "must be below R/2");
  m.shaft_tilt = rd.scalar(n, s, "shaft_tilt", Kind::kAngle);
  m.hub_body = rd.vec3(n, s, "hub_position", Kind::kLength);
}

void read_tail_rotor(const Reader& rd, const YAML::Node& root, TailRotorParams& t) {
  const std::string s = "tail_rotor";
  const YAML::Node n =
      rd.section(root, "", s,
                 {"blades", "radius", "chord", "gearing", "lift_slope", "twist", "delta0", "delta2",
                  "flap_inertia", "flap_spring", "tan_delta3", "cant", "hub_position"});
  read_blades(rd, n, s, t);
  t.gearing = rd.positive(n, s, "gearing", Kind::kNone);
  t.k3 = rd.scalar(n, s, "tan_delta3", Kind::kNone);
  t.cant = rd.scalar(n, s, "cant", Kind::kAngle);
  t.hub_body = rd.vec3(n, s, "hub_position", Kind::kLength);
}

void read_fuselage(const Reader& rd, const YAML::Node& root, FuselageParams& f) {
  const std::string s = "fuselage";
  const YAML::Node n =
      rd.section(root, "", s,
                 {"side_area", "plan_area", "length", "aero_centre", "alpha", "cd_alpha",
                  "cl_alpha", "cm_alpha", "beta", "cd_beta", "cy_beta", "croll_beta", "cn_beta",
                  "cd_alpha90", "cd_beta90", "cm_90", "croll_90", "cn_90"});
  f.side_area = rd.positive(n, s, "side_area", Kind::kArea);
  f.plan_area = rd.positive(n, s, "plan_area", Kind::kArea);
  f.length = rd.positive(n, s, "length", Kind::kLength);
  f.aero_centre_body = rd.vec3(n, s, "aero_centre", Kind::kLength);
  const std::vector<double> alpha = rd.list(n, s, "alpha", Kind::kAngle);
  const std::vector<double> beta = rd.list(n, s, "beta", Kind::kAngle);
  auto tab = [&](const std::string& key, const std::vector<double>& x) {
    return make_table(rd, s + "." + key, x, rd.list(n, s, key, Kind::kNone), false);
  };
  const Table cd_a = tab("cd_alpha", alpha);
  const Table cl_a = tab("cl_alpha", alpha);
  const Table cm_a = tab("cm_alpha", alpha);
  const Table cd_b = tab("cd_beta", beta);
  const Table cy_b = tab("cy_beta", beta);
  const Table cr_b = tab("croll_beta", beta);
  const Table cn_b = tab("cn_beta", beta);
  if (alpha.front() > 0.0 || alpha.back() < 0.0 || alpha.back() >= 0.5 * kPi ||
      alpha.front() <= -0.5 * kPi) {
    rd.fail(s + ".alpha", "range must contain 0 and lie inside (-90, 90) deg");
  }
  if (beta.front() > 0.0 || beta.back() < 0.0 || beta.back() >= 0.5 * kPi ||
      beta.front() <= -0.5 * kPi) {
    rd.fail(s + ".beta", "range must contain 0 and lie inside (-90, 90) deg");
  }
  const double cda90 = rd.non_negative(n, s, "cd_alpha90", Kind::kNone);
  const double cdb90 = rd.non_negative(n, s, "cd_beta90", Kind::kNone);
  const double cm90 = rd.scalar(n, s, "cm_90", Kind::kNone);
  const double cl90 = rd.scalar(n, s, "croll_90", Kind::kNone);
  const double cn90 = rd.scalar(n, s, "cn_90", Kind::kNone);
  using std::abs;
  using std::cos;
  using std::sin;
  f.cd_alpha = full_range(cd_a, kPi, [&](double a) { return cda90 * std::pow(abs(sin(a)), 3); });
  f.cl_alpha =
      full_range(cl_a, kPi, [&](double a) { return cda90 * abs(sin(a)) * sin(a) * cos(a); });
  f.cm_alpha = full_range(cm_a, kPi, [&](double a) { return cm90 * abs(sin(a)) * sin(a); });
  const double half = 0.5 * kPi;
  f.cd_beta = full_range(cd_b, half, [&](double b) { return cdb90 * std::pow(abs(sin(b)), 3); });
  f.cy_beta =
      full_range(cy_b, half, [&](double b) { return -cdb90 * abs(sin(b)) * sin(b) * cos(b); });
  f.croll_beta = full_range(cr_b, half, [&](double b) { return cl90 * abs(sin(b)) * sin(b); });
  f.cn_beta = full_range(cn_b, half, [&](double b) { return cn90 * abs(sin(b)) * sin(b); });
}

void read_surface(const Reader& rd, const YAML::Node& root, const std::string& s,
                  SurfaceParams& sp) {
  const YAML::Node n = rd.section(
      root, "", s, {"area", "incidence", "position", "angle", "lift", "drag", "stall_rounding"});
  sp.area = rd.positive(n, s, "area", Kind::kArea);
  sp.incidence = rd.scalar(n, s, "incidence", Kind::kAngle);
  sp.position_body = rd.vec3(n, s, "position", Kind::kLength);
  const std::vector<double> angle = rd.list(n, s, "angle", Kind::kAngle);
  const double rounding = rd.non_negative(n, s, "stall_rounding", Kind::kAngle);
  sp.lift = make_table(rd, s + ".lift", angle, rd.list(n, s, "lift", Kind::kNone), false, rounding);
  sp.drag = make_table(rd, s + ".drag", angle, rd.list(n, s, "drag", Kind::kNone), true);
}

void read_rest(const Reader& rd, const YAML::Node& root, VehicleParams& p) {
  const YAML::Node dw = rd.section(root, "", "downwash", {"wake_factor", "transition"});
  p.downwash.wake_factor = rd.non_negative(dw, "downwash", "wake_factor", Kind::kNone);
  p.downwash.transition = rd.positive(dw, "downwash", "transition", Kind::kLength);
  const std::string e = "engines";
  const YAML::Node en = rd.section(
      root, "", e,
      {"count", "takeoff_power", "max_continuous_power", "transmission_loss", "lapse_exponent"});
  p.engines.count = rd.count(en, e, "count");
  p.engines.takeoff_power = rd.positive(en, e, "takeoff_power", Kind::kPower);
  p.engines.max_continuous_power = rd.positive(en, e, "max_continuous_power", Kind::kPower);
  p.engines.transmission_loss = rd.non_negative(en, e, "transmission_loss", Kind::kNone);
  if (p.engines.transmission_loss >= 1.0) rd.fail(e + ".transmission_loss", "must be below 1");
  p.engines.lapse_exponent = rd.non_negative(en, e, "lapse_exponent", Kind::kNone);
  const YAML::Node c = rd.section(root, "", "controls", {"a1", "b1", "theta0_mr", "theta0_tr"});
  const char* names[4] = {"a1", "b1", "theta0_mr", "theta0_tr"};
  for (int i = 0; i < 4; ++i) {
    const std::string path = std::string("controls.") + names[i];
    const YAML::Node lim = rd.section(c, "controls", names[i], {"min", "max"});
    p.limits.min[static_cast<std::size_t>(i)] = rd.scalar(lim, path, "min", Kind::kAngle);
    p.limits.max[static_cast<std::size_t>(i)] = rd.scalar(lim, path, "max", Kind::kAngle);
    if (!(p.limits.min[static_cast<std::size_t>(i)] < p.limits.max[static_cast<std::size_t>(i)])) {
      rd.fail(path, "min must be below max");
    }
  }
}

}  // namespace

VehicleParams parse_vehicle_yaml(const std::string& text, const std::string& origin) {
  const Reader rd(origin);
  const YAML::Node root = rd.parse(text);
  if (!root.IsMap()) throw VehicleFileError(origin + ": expected a YAML map at the top level");
  rd.check_keys(root, "",
                {"name", "description", "mass", "inertia", "main_rotor", "tail_rotor", "fuselage",
                 "tailplane", "fin", "downwash", "engines", "controls"});
  VehicleParams p;
  p.name = rd.text(root["name"], "name");
  if (p.name.empty()) rd.fail("name", "empty name");
  try {
    read_mass(rd, root, p);
    read_main_rotor(rd, root, p.main_rotor);
    read_tail_rotor(rd, root, p.tail_rotor);
    read_fuselage(rd, root, p.fuselage);
    read_surface(rd, root, "tailplane", p.tailplane);
    read_surface(rd, root, "fin", p.fin);
    read_rest(rd, root, p);
  } catch (const YAML::Exception& ex) {
    throw VehicleFileError(origin + ": malformed file: " + ex.what());
  }
  return p;
}

VehicleParams load_vehicle_file(const std::string& path) {
  return parse_vehicle_yaml(
      config::read_text_file<VehicleFileError>(path, "cannot open vehicle file"), path);
}

}  // namespace helix::vehicle
