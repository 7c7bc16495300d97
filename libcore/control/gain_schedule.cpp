#include "control/gain_schedule.hpp"

#include <yaml-cpp/yaml.h>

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

// A YAML node that must be present, with `where` naming the file and field.
YAML::Node need(const YAML::Node& node, const std::string& key, const std::string& where) {
  const YAML::Node n = node[key];
  if (!n) throw GainScheduleError(where + "." + key + ": missing field");
  return n;
}

double number(const YAML::Node& node, const std::string& key, const std::string& where) {
  const YAML::Node n = need(node, key, where);
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw GainScheduleError(where + "." + key + ": not a number");
  }
  if (!std::isfinite(v)) throw GainScheduleError(where + "." + key + ": not finite");
  return v;
}

template <std::size_t N>
std::array<double, N> numbers(const YAML::Node& node, const std::string& key,
                              const std::string& where) {
  const YAML::Node n = need(node, key, where);
  if (!n.IsSequence() || n.size() != N) {
    throw GainScheduleError(where + "." + key + ": needs " + std::to_string(N) + " numbers");
  }
  std::array<double, N> a{};
  for (std::size_t i = 0; i < N; ++i) {
    try {
      a[i] = n[i].as<double>();
    } catch (const YAML::Exception&) {
      throw GainScheduleError(where + "." + key + ": not a number");
    }
    if (!std::isfinite(a[i])) throw GainScheduleError(where + "." + key + ": not finite");
  }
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
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw GainScheduleError(path + ": cannot open");
  } catch (const YAML::Exception& e) {
    throw GainScheduleError(path + ": not YAML: " + e.what());
  }
  if (!root.IsMap()) throw GainScheduleError(path + ": not a gains file");
  const double version = number(root, "format_version", path);
  if (version != kGainsFormatVersion) {
    throw GainScheduleError(path + ": format_version " + std::to_string(static_cast<int>(version)) +
                            " is not " + std::to_string(kGainsFormatVersion));
  }
  GainSchedule s;
  s.library_id = need(root, "library_id", path).as<std::string>();
  s.library_revision = static_cast<std::uint64_t>(number(root, "library_revision", path));
  const YAML::Node d = need(root, "design", path);
  const std::string dw = path + ": design";
  s.design.weights.w_y = numbers<kOutputs>(d, "w_y", dw);
  s.design.weights.w_u = numbers<kControls>(d, "w_u", dw);
  s.design.actuator_time_constant = number(d, "actuator_time_constant", dw);
  const std::array<double, 4> sd = numbers<4>(d, "initial_sd", dw);
  s.design.sd_velocity = sd[0];
  s.design.sd_rate = sd[1];
  s.design.sd_angle = sd[2];
  s.design.sd_servo = sd[3];
  const YAML::Node c = need(root, "compensator", path);
  const std::string cw = path + ": compensator";
  s.compensator.period = number(c, "period", cw);
  s.compensator.kp = numbers<3>(c, "kp", cw);
  s.compensator.ki = numbers<3>(c, "ki", cw);
  s.compensator.kd = numbers<3>(c, "kd", cw);
  s.compensator.kp_heading = number(c, "kp_heading", cw);
  s.compensator.ki_heading = number(c, "ki_heading", cw);
  s.compensator.max_correction = numbers<4>(c, "max_correction", cw);
  if (!(s.compensator.period > 0.0)) throw GainScheduleError(cw + ".period: must be > 0");
  const YAML::Node trims = need(root, "trims", path);
  if (!trims.IsSequence()) throw GainScheduleError(path + ": trims: not a list");
  for (std::size_t i = 0; i < trims.size(); ++i) {
    const std::string w = path + ": trims[" + std::to_string(i) + "]";
    TrimGain g;
    g.trim_id = static_cast<std::uint32_t>(number(trims[i], "trim_id", w));
    g.status = status_of(need(trims[i], "status", w).as<std::string>(), w + ".status");
    g.reason = need(trims[i], "reason", w).as<std::string>();
    g.iterations = static_cast<int>(number(trims[i], "iterations", w));
    g.cost = number(trims[i], "cost", w);
    g.lqr_cost = number(trims[i], "lqr_cost", w);
    const std::array<double, kControls* kOutputs> k =
        numbers<kControls * kOutputs>(trims[i], "k", w);
    for (int r = 0; r < kControls; ++r) {
      for (int col = 0; col < kOutputs; ++col)
        g.k(r, col) = k[static_cast<std::size_t>(r * kOutputs + col)];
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
