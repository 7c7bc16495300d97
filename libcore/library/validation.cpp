// The semantic validation of a motion library (section II-D): finite numbers, non-negative
// magnitudes, ΔR (28) a rotation, unique ids, no dangling trim ids, ordered samples, UTF-8.
#include "library/validation.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <unordered_set>

namespace helix::library {
namespace {

// Tolerances of validate_library.
constexpr double kOrthonormalTolerance = 1e-9;  // max |R^T R - I| of ΔR
constexpr double kSampleTimeTolerance = 1e-9;   // sample t <= duration + 1e-9 max(1, duration)

// Shortest text that reads back to the same double ("0.1", "nan", "-inf").
std::string format_double(double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

bool is_utf8(const std::string& s) {
  std::size_t i = 0;
  const std::size_t n = s.size();
  while (i < n) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t extra = 0;
    std::uint32_t code = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if (c >= 0xC2 && c <= 0xDF) {
      extra = 1;
      code = c & 0x1Fu;
    } else if (c >= 0xE0 && c <= 0xEF) {
      extra = 2;
      code = c & 0x0Fu;
    } else if (c >= 0xF0 && c <= 0xF4) {
      extra = 3;
      code = c & 0x07u;
    } else {
      return false;
    }
    if (n - i <= extra) {
      return false;
    }
    for (std::size_t k = 1; k <= extra; ++k) {
      const auto d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xC0u) != 0x80u) {
        return false;
      }
      code = (code << 6) | (d & 0x3Fu);
    }
    const bool overlong = (extra == 2 && code < 0x800) || (extra == 3 && code < 0x10000);
    if (overlong || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) {
      return false;
    }
    i += extra + 1;
  }
  return true;
}

// A short printable form of a name for messages.
std::string shown_name(const std::string& name) {
  if (!is_utf8(name)) {
    return "<not UTF-8>";
  }
  constexpr std::size_t kMax = 48;
  if (name.size() <= kMax) {
    return '"' + name + '"';
  }
  std::size_t cut = kMax;
  while (cut > 0 && (static_cast<unsigned char>(name[cut]) & 0xC0u) == 0x80u) {
    --cut;
  }
  return '"' + name.substr(0, cut) + "...\"";
}

// Where a problem is; rendered into text only when there is one (validation of a sound library
// builds no strings).
struct Where {
  const char* kind = nullptr;  // "trims", "maneuvers" or nullptr for the library itself
  std::size_t index = 0;
  std::uint32_t id = kNoId;
  const std::string* name = nullptr;
  std::size_t sample = kNoSample;
  static constexpr std::size_t kNoSample = std::numeric_limits<std::size_t>::max();

  std::string str() const {
    if (kind == nullptr) {
      return "library";
    }
    std::string s = record_label(kind, index, id, *name);
    if (sample != kNoSample) {
      s += ".samples[" + std::to_string(sample) + "]";
    }
    return s;
  }
};

class Validator {
 public:
  std::vector<std::string> problems;

  void add(const Where& where, const std::string& what) {
    problems.push_back(where.str() + ": " + what);
  }
  void finite(const Where& w, const char* field, const char* sub, double x) {
    if (!std::isfinite(x)) {
      add(w, std::string(field) + sub + " is " + format_double(x));
    }
  }
  void finite(const Where& w, const char* field, double x) { finite(w, field, "", x); }
  void non_negative(const Where& w, const char* field, double x) {
    finite(w, field, x);
    if (x < 0.0) {
      add(w, std::string(field) + " is negative (" + format_double(x) + ")");
    }
  }
  void non_negative(const Where& w, const char* field, int x) {
    if (x < 0) {
      add(w, std::string(field) + " is negative (" + std::to_string(x) + ")");
    }
  }
  void vec3(const Where& w, const char* field, const Vec3d& v) {
    finite(w, field, ".x", v.x());
    finite(w, field, ".y", v.y());
    finite(w, field, ".z", v.z());
  }
  void euler(const Where& w, const char* field, const kinematics::Euler321<double>& e) {
    finite(w, field, ".psi", e.psi);
    finite(w, field, ".theta", e.theta);
    finite(w, field, ".phi", e.phi);
  }
  void controls(const Where& w, const char* field, const vehicle::Controls<double>& u) {
    finite(w, field, ".a1", u.a1);
    finite(w, field, ".b1", u.b1);
    finite(w, field, ".theta0_mr", u.theta0_mr);
    finite(w, field, ".theta0_tr", u.theta0_tr);
  }
  // The motion state a trim holds and a sample records.
  template <class X>
  void state(const Where& w, const X& x) {
    vec3(w, "v_body", x.v_body);
    vec3(w, "omega_body", x.omega_body);
    euler(w, "attitude", x.attitude);
    controls(w, "controls", x.controls);
  }
  void report(const Where& w, const SolverReport& r) {
    non_negative(w, "report.iterations", r.iterations);
    non_negative(w, "report.outer_iterations", r.outer_iterations);
    non_negative(w, "report.grid_elements", r.grid_elements);
    non_negative(w, "report.residual", r.residual);
    non_negative(w, "report.constraint_violation", r.constraint_violation);
    non_negative(w, "report.optimality", r.optimality);
    non_negative(w, "report.solve_time", r.solve_time);
  }
  void utf8(const Where& w, const char* field, const std::string& s) {
    if (!is_utf8(s)) {
      add(w, std::string(field) + " is not valid UTF-8");
    }
  }
};

void validate_trim(Validator& check, const Where& where, const Trim& trim) {
  if (trim.id == kNoId) {
    check.add(where, "id is 0 (kNoId)");
  }
  check.utf8(where, "name", trim.name);
  check.non_negative(where, "condition.speed", trim.condition.speed);
  check.finite(where, "condition.climb_rate", trim.condition.climb_rate);
  check.finite(where, "condition.turn_rate", trim.condition.turn_rate);
  check.finite(where, "condition.altitude", trim.condition.altitude);
  check.finite(where, "condition.sideslip", trim.condition.sideslip);
  check.state(where, trim);
  check.finite(where, "power_required", trim.power_required);
  check.non_negative(where, "load_factor", trim.load_factor);
  check.report(where, trim.report);
}

void validate_rotation(Validator& check, const Where& where, const Mat3d& r) {
  static const char* const kEntries[3][3] = {
      {"(0,0)", "(0,1)", "(0,2)"}, {"(1,0)", "(1,1)", "(1,2)"}, {"(2,0)", "(2,1)", "(2,2)"}};
  if (!r.allFinite()) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        check.finite(where, "delta_rotation", kEntries[i][j], r(i, j));
      }
    }
    return;
  }
  const double error = (r.transpose() * r - Mat3d::Identity()).cwiseAbs().maxCoeff();
  const double det = r.determinant();
  if (!(error <= kOrthonormalTolerance) || det < 0.0) {
    check.add(where, "delta_rotation is not a rotation: max |R^T R - I| = " + format_double(error) +
                         ", det = " + format_double(det) + " (non-orthonormal)");
  }
}

void validate_maneuver(Validator& check, const Where& where, const Maneuver& m,
                       const std::unordered_set<std::uint32_t>& trim_ids) {
  if (m.id == kNoId) {
    check.add(where, "id is 0 (kNoId)");
  }
  check.utf8(where, "name", m.name);
  if (!trim_ids.contains(m.from_trim)) {
    check.add(where, "from_trim " + std::to_string(m.from_trim) +
                         " is not a trim of the library (dangling trim id)");
  }
  if (!trim_ids.contains(m.to_trim)) {
    check.add(where, "to_trim " + std::to_string(m.to_trim) +
                         " is not a trim of the library (dangling trim id)");
  }
  check.non_negative(where, "duration", m.duration);
  check.vec3(where, "delta_r_local", m.delta_r_local);
  validate_rotation(check, where, m.delta_rotation);
  check.finite(where, "delta_chi", m.delta_chi);
  check.non_negative(where, "max_load_factor", m.max_load_factor);
  check.finite(where, "n_max", m.n_max);
  if (!(m.n_max > 0.0)) {
    check.add(where, "n_max is not positive (" + format_double(m.n_max) + ")");
  }
  check.report(where, m.report);
  check.non_negative(where, "verification.speed_error", m.verification.speed_error);
  check.non_negative(where, "verification.attitude_error", m.verification.attitude_error);
  check.non_negative(where, "verification.body_rate_error", m.verification.body_rate_error);
  check.non_negative(where, "verification.track_error", m.verification.track_error);
  check.non_negative(where, "verification.position_error", m.verification.position_error);
  const double t_end = m.duration + kSampleTimeTolerance * std::max(1.0, std::abs(m.duration));
  Where at = where;
  for (std::size_t k = 0; k < m.samples.size(); ++k) {
    const ManeuverSample& s = m.samples[k];
    at.sample = k;
    check.non_negative(at, "t", s.t);
    check.vec3(at, "r_local", s.r_local);
    check.state(at, s);
    check.non_negative(at, "load_factor", s.load_factor);
    if (k > 0 && s.t < m.samples[k - 1].t) {
      check.add(at, "t = " + format_double(s.t) + " is before the previous sample's t = " +
                        format_double(m.samples[k - 1].t));
    }
    if (std::isfinite(m.duration) && s.t > t_end) {
      check.add(
          at, "t = " + format_double(s.t) + " is after the duration " + format_double(m.duration));
    }
  }
}

}  // namespace

std::string record_label(const char* kind, std::size_t index, std::uint32_t id,
                         const std::string& name) {
  return std::string(kind) + "[" + std::to_string(index) + "] (id " + std::to_string(id) + " " +
         shown_name(name) + ")";
}

std::string summarize_problems(const std::vector<std::string>& problems) {
  if (problems.empty()) {
    return "";
  }
  std::string summary = problems.front();
  if (problems.size() > 1) {
    summary += " (and " + std::to_string(problems.size() - 1) + " more)";
  }
  return summary;
}

std::vector<std::string> validate_library(const MotionLibrary& library) {
  Validator check;
  check.utf8(Where{}, "library_id", library.library_id);
  check.utf8(Where{}, "vehicle_name", library.vehicle_name);

  std::unordered_map<std::uint32_t, std::size_t> trim_index;
  std::unordered_set<std::uint32_t> trim_ids;
  for (std::size_t i = 0; i < library.trims.size(); ++i) {
    const Trim& trim = library.trims[i];
    const Where where{"trims", i, trim.id, &trim.name};
    validate_trim(check, where, trim);
    const auto [it, inserted] = trim_index.emplace(trim.id, i);
    if (!inserted && trim.id != kNoId) {
      check.add(where, "duplicate trim id " + std::to_string(trim.id) + " (also trims[" +
                           std::to_string(it->second) + "])");
    }
    trim_ids.insert(trim.id);
  }
  trim_ids.erase(kNoId);

  std::unordered_map<std::uint32_t, std::size_t> maneuver_index;
  for (std::size_t i = 0; i < library.maneuvers.size(); ++i) {
    const Maneuver& maneuver = library.maneuvers[i];
    const Where where{"maneuvers", i, maneuver.id, &maneuver.name};
    validate_maneuver(check, where, maneuver, trim_ids);
    const auto [it, inserted] = maneuver_index.emplace(maneuver.id, i);
    if (!inserted && maneuver.id != kNoId) {
      check.add(where, "duplicate maneuver id " + std::to_string(maneuver.id) +
                           " (also maneuvers[" + std::to_string(it->second) + "])");
    }
  }
  return std::move(check.problems);
}

}  // namespace helix::library
