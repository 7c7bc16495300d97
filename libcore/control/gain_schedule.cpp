#include "control/gain_schedule.hpp"

#include <yaml-cpp/yaml.h>

#include "config/yaml_fields.hpp"

#include <cmath>
#include <fstream>

namespace helix::control {
namespace {

using Status = OutputFeedbackResult::Status;

const char* status_name(Status s) {
  switch (s) {
    case Status::kConverged:
      return "converged";
    case Status::kMaxIterations:
      return "max_iterations";
    case Status::kStalled:
      return "stalled";
    case Status::kUnstableStart:
      return "unstable_start";
    case Status::kBadInput:
      return "bad_input";
  }
  return "bad_input";
}

Status status_of(const std::string& s, const std::string& where) {
  for (Status v : {Status::kConverged, Status::kMaxIterations, Status::kStalled,
                   Status::kUnstableStart, Status::kBadInput}) {
    if (s == status_name(v)) return v;
  }
  throw GainScheduleError(where + ": unknown status '" + s + "'");
}

template <std::size_t N>
void emit_array(YAML::Emitter& out, const char* key, const std::array<double, N>& a) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double v : a) out << v;
  out << YAML::EndSeq;
}

using Fields = config::YamlFields<GainScheduleError>;

// parent[key], which must be present; fails at "<path>.<key>: missing field".
YAML::Node need(const Fields& f, const YAML::Node& parent, const std::string& path,
                const std::string& key) {
  const YAML::Node n = parent[key];
  if (!n) f.fail(Fields::join(path, key), "missing field");
  return n;
}

double number(const Fields& f, const YAML::Node& parent, const std::string& path,
              const std::string& key) {
  return f.number(need(f, parent, path, key), Fields::join(path, key));
}

template <std::size_t N>
std::array<double, N> numbers(const Fields& f, const YAML::Node& parent, const std::string& path,
                              const std::string& key) {
  const std::string field = Fields::join(path, key);
  const YAML::Node n = need(f, parent, path, key);
  if (!n.IsSequence() || n.size() != N) f.fail(field, "needs " + std::to_string(N) + " numbers");
  std::array<double, N> a{};
  for (std::size_t i = 0; i < N; ++i) a[i] = f.number(n[i], Fields::at(field, i));
  return a;
}

}  // namespace

const TrimGain* GainSchedule::find(std::uint32_t trim_id) const {
  for (const TrimGain& g : gains) {
    if (g.trim_id == trim_id) return g.ok() ? &g : nullptr;
  }
  return nullptr;
}

int GainSchedule::converged() const {
  int n = 0;
  for (const TrimGain& g : gains) n += g.ok() ? 1 : 0;
  return n;
}

GainSchedule design_gain_schedule(const vehicle::VehicleParams& params,
                                  const library::MotionLibrary& library,
                                  const GainDesignOptions& design,
                                  const CompensatorGains& compensator) {
  GainSchedule s;
  s.library_id = library.library_id;
  s.library_revision = library.revision;
  s.design = design;
  s.compensator = compensator;
  for (const library::Trim& t : library.trims)
    s.gains.push_back(design_trim_gain(params, t, design));
  return s;
}

void save_gain_schedule(const GainSchedule& s, const std::string& path) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "format_version" << YAML::Value << kGainsFormatVersion;
  out << YAML::Key << "library_id" << YAML::Value << s.library_id;
  out << YAML::Key << "library_revision" << YAML::Value << s.library_revision;
  out << YAML::Key << "design" << YAML::Value << YAML::BeginMap;
  emit_array(out, "w_y", s.design.weights.w_y);
  emit_array(out, "w_u", s.design.weights.w_u);
  out << YAML::Key << "actuator_time_constant" << YAML::Value << s.design.actuator_time_constant;
  emit_array(out, "initial_sd",
             std::array<double, 4>{s.design.sd_velocity, s.design.sd_rate, s.design.sd_angle,
                                   s.design.sd_servo});
  out << YAML::EndMap;
  const CompensatorGains& c = s.compensator;
  out << YAML::Key << "compensator" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "period" << YAML::Value << c.period;
  emit_array(out, "kp", c.kp);
  emit_array(out, "ki", c.ki);
  emit_array(out, "kd", c.kd);
  out << YAML::Key << "kp_heading" << YAML::Value << c.kp_heading;
  out << YAML::Key << "ki_heading" << YAML::Value << c.ki_heading;
  emit_array(out, "max_correction", c.max_correction);
  out << YAML::EndMap;
  out << YAML::Key << "trims" << YAML::Value << YAML::BeginSeq;
  for (const TrimGain& g : s.gains) {
    out << YAML::BeginMap;
    out << YAML::Key << "trim_id" << YAML::Value << g.trim_id;
    out << YAML::Key << "status" << YAML::Value << status_name(g.status);
    out << YAML::Key << "reason" << YAML::Value << g.reason;
    out << YAML::Key << "iterations" << YAML::Value << g.iterations;
    out << YAML::Key << "cost" << YAML::Value << g.cost;
    out << YAML::Key << "lqr_cost" << YAML::Value << g.lqr_cost;
    out << YAML::Key << "k" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int i = 0; i < kControls; ++i) {
      for (int j = 0; j < kOutputs; ++j) out << g.k(i, j);
    }
    out << YAML::EndSeq << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    if (!f) throw GainScheduleError(path + ": cannot open for writing");
    f << "# helix gains file (docs/control.md): LQR output gains per library trim (eq 66)\n"
      << out.c_str() << '\n';
    if (!f) throw GainScheduleError(path + ": write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    throw GainScheduleError(path + ": cannot replace the file");
  }
}

GainSchedule load_gain_schedule(const std::string& path) {
  const Fields f(path);
  const YAML::Node root =
      f.parse(config::read_text_file<GainScheduleError>(path, "cannot open"), "not YAML");
  if (!root.IsMap()) throw GainScheduleError(path + ": not a gains file");
  const double version = number(f, root, "", "format_version");
  if (version != kGainsFormatVersion) {
    f.fail("format_version", std::to_string(static_cast<int>(version)) + " is not " +
                                 std::to_string(kGainsFormatVersion));
  }
  GainSchedule s;
  s.library_id = f.as<std::string>(need(f, root, "", "library_id"), "library_id", "not a string");
  s.library_revision = static_cast<std::uint64_t>(number(f, root, "", "library_revision"));
  const YAML::Node d = need(f, root, "", "design");
  s.design.weights.w_y = numbers<kOutputs>(f, d, "design", "w_y");
  s.design.weights.w_u = numbers<kControls>(f, d, "design", "w_u");
  s.design.actuator_time_constant = number(f, d, "design", "actuator_time_constant");
  const std::array<double, 4> sd = numbers<4>(f, d, "design", "initial_sd");
  s.design.sd_velocity = sd[0];
  s.design.sd_rate = sd[1];
  s.design.sd_angle = sd[2];
  s.design.sd_servo = sd[3];
  const YAML::Node c = need(f, root, "", "compensator");
  s.compensator.period = number(f, c, "compensator", "period");
  s.compensator.kp = numbers<3>(f, c, "compensator", "kp");
  s.compensator.ki = numbers<3>(f, c, "compensator", "ki");
  s.compensator.kd = numbers<3>(f, c, "compensator", "kd");
  s.compensator.kp_heading = number(f, c, "compensator", "kp_heading");
  s.compensator.ki_heading = number(f, c, "compensator", "ki_heading");
  s.compensator.max_correction = numbers<4>(f, c, "compensator", "max_correction");
  if (!(s.compensator.period > 0.0)) f.fail("compensator.period", "must be > 0");
  const YAML::Node trims = need(f, root, "", "trims");
  if (!trims.IsSequence()) f.fail("trims", "not a list");
  for (std::size_t i = 0; i < trims.size(); ++i) {
    const std::string w = Fields::at("trims", i);
    TrimGain g;
    g.trim_id = static_cast<std::uint32_t>(number(f, trims[i], w, "trim_id"));
    g.status =
        status_of(f.as<std::string>(need(f, trims[i], w, "status"), w + ".status", "not a string"),
                  path + ": " + w + ".status");
    g.reason = f.as<std::string>(need(f, trims[i], w, "reason"), w + ".reason", "not a string");
    g.iterations = static_cast<int>(number(f, trims[i], w, "iterations"));
    g.cost = number(f, trims[i], w, "cost");
    g.lqr_cost = number(f, trims[i], w, "lqr_cost");
    constexpr std::size_t kEntries = std::size_t{kControls} * std::size_t{kOutputs};
    const std::array<double, kEntries> k = numbers<kEntries>(f, trims[i], w, "k");
    for (int r = 0; r < kControls; ++r) {
      for (int col = 0; col < kOutputs; ++col)
        g.k(r, col) = k[static_cast<std::size_t>(r) * kOutputs + static_cast<std::size_t>(col)];
    }
    s.gains.push_back(g);
  }
  return s;
}

void check_gains_match(const GainSchedule& s, const library::MotionLibrary& library) {
  if (s.library_id != library.library_id || s.library_revision != library.revision) {
    throw GainScheduleError("gains for library '" + s.library_id + "' revision " +
                            std::to_string(s.library_revision) + " do not fit library '" +
                            library.library_id + "' revision " + std::to_string(library.revision));
  }
  for (const library::Trim& t : library.trims) {
    bool found = false;
    for (const TrimGain& g : s.gains) found = found || g.trim_id == t.id;
    if (!found) {
      throw GainScheduleError("gains for library '" + s.library_id + "' have no entry for trim " +
                              std::to_string(t.id) + " (" + t.name + ")");
    }
  }
}

}  // namespace helix::control
