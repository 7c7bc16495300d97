// Independent references for the library tests: a bit-at-a-time CRC-32 and a writer of the file
// format, versions 2 and 1, transcribed from docs/library-format.md (not from library_codec.cpp),
// recording where each count and a few values sit so the tests can corrupt them precisely.
#pragma once

#include <cstdint>
#include <cstring>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "library/motion_library.hpp"

namespace helix::library::reference {

// CRC-32/IEEE, one bit at a time from the definition (no table), zlib-chainable.
inline std::uint32_t bitwise_crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0) {
  std::uint32_t c = ~crc;
  for (std::uint8_t byte : bytes) {
    c ^= byte;
    for (int bit = 0; bit < 8; ++bit) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

// The file of docs/library-format.md, field by field; `offsets` maps labels such as
// "trims[1].id" or "maneuvers[0].sample_count" to file offsets. Version 1 is version 2 with a
// copy of condition.turn_rate after each trim's controls ("trims[i].turn_rate_copy").
class SpecWriter {
 public:
  std::vector<std::uint8_t> bytes;
  std::map<std::string, std::size_t> offsets;

  void mark(const std::string& label) { offsets[label] = bytes.size(); }
  void u8(unsigned x) { bytes.push_back(static_cast<std::uint8_t>(x)); }
  void u32(std::uint32_t x) {
    u8(x & 0xFF);
    u8((x >> 8) & 0xFF);
    u8((x >> 16) & 0xFF);
    u8((x >> 24) & 0xFF);
  }
  void u64(std::uint64_t x) {
    u32(static_cast<std::uint32_t>(x & 0xFFFFFFFFu));
    u32(static_cast<std::uint32_t>(x >> 32));
  }
  void f64(double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    u64(bits);
  }
  void boolean(bool x) { u8(x ? 1 : 0); }
  void i32(int x) { u32(static_cast<std::uint32_t>(x)); }
  void str(const std::string& label, const std::string& s) {
    mark(label);
    u32(static_cast<std::uint32_t>(s.size()));
    for (char c : s) u8(static_cast<unsigned char>(c));
  }
  void vec3(const Vec3d& v) {
    f64(v(0));
    f64(v(1));
    f64(v(2));
  }
  void euler(const kinematics::Euler321<double>& e) {
    f64(e.psi);
    f64(e.theta);
    f64(e.phi);
  }
  void controls(const vehicle::Controls<double>& u) {
    f64(u.a1);
    f64(u.b1);
    f64(u.theta0_mr);
    f64(u.theta0_tr);
  }
  void report(const std::string& label, const SolverReport& r) {
    mark(label + ".converged");
    boolean(r.converged);
    i32(r.iterations);
    i32(r.outer_iterations);
    i32(r.grid_elements);
    f64(r.residual);
    f64(r.constraint_violation);
    f64(r.optimality);
    f64(r.solve_time);
  }

  void file(const MotionLibrary& lib, std::uint32_t version = 2) {
    bytes.clear();
    offsets.clear();
    for (char c : std::string("HELIXLIB")) u8(static_cast<unsigned char>(c));
    mark("version");
    u32(version);
    mark("flags");
    u32(0);
    mark("payload_size");
    u64(0);
    mark("crc");
    u32(0);
    str("library_id", lib.library_id);
    str("vehicle_name", lib.vehicle_name);
    u64(lib.revision);
    mark("trim_count");
    u32(static_cast<std::uint32_t>(lib.trims.size()));
    for (std::size_t i = 0; i < lib.trims.size(); ++i) {
      const Trim& t = lib.trims[i];
      const std::string at = "trims[" + std::to_string(i) + "]";
      mark(at + ".id");
      u32(t.id);
      str(at + ".name", t.name);
      f64(t.condition.speed);
      f64(t.condition.climb_rate);
      f64(t.condition.turn_rate);
      f64(t.condition.altitude);
      f64(t.condition.sideslip);
      vec3(t.v_body);
      vec3(t.omega_body);
      euler(t.attitude);
      controls(t.controls);
      if (version == 1) {
        mark(at + ".turn_rate_copy");
        f64(t.condition.turn_rate);
      }
      f64(t.power_required);
      f64(t.load_factor);
      report(at + ".report", t.report);
    }
    mark("maneuver_count");
    u32(static_cast<std::uint32_t>(lib.maneuvers.size()));
    for (std::size_t i = 0; i < lib.maneuvers.size(); ++i) {
      const Maneuver& m = lib.maneuvers[i];
      const std::string at = "maneuvers[" + std::to_string(i) + "]";
      mark(at + ".id");
      u32(m.id);
      str(at + ".name", m.name);
      mark(at + ".from_trim");
      u32(m.from_trim);
      u32(m.to_trim);
      mark(at + ".duration");
      f64(m.duration);
      vec3(m.delta_r_local);
      mark(at + ".delta_rotation");
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) f64(m.delta_rotation(r, c));
      }
      f64(m.delta_chi);
      f64(m.max_load_factor);
      f64(m.n_max);
      report(at + ".report", m.report);
      mark(at + ".verification.passed");
      boolean(m.verification.passed);
      f64(m.verification.speed_error);
      f64(m.verification.attitude_error);
      f64(m.verification.body_rate_error);
      f64(m.verification.track_error);
      f64(m.verification.position_error);
      mark(at + ".sample_count");
      u32(static_cast<std::uint32_t>(m.samples.size()));
      for (std::size_t k = 0; k < m.samples.size(); ++k) {
        const ManeuverSample& s = m.samples[k];
        mark(at + ".samples[" + std::to_string(k) + "].t");
        f64(s.t);
        vec3(s.r_local);
        vec3(s.v_body);
        vec3(s.omega_body);
        euler(s.attitude);
        controls(s.controls);
        f64(s.load_factor);
      }
    }
    const std::uint64_t payload = bytes.size() - 28;
    for (int k = 0; k < 8; ++k) bytes[16 + k] = static_cast<std::uint8_t>(payload >> (8 * k));
    reseal(bytes);
  }

  // Recomputes the CRC field of a (possibly edited) file image: bytes 8..23 then 28..end.
  static void reseal(std::vector<std::uint8_t>& file) {
    const std::span<const std::uint8_t> all(file);
    const std::uint32_t crc = bitwise_crc32(all.subspan(28), bitwise_crc32(all.subspan(8, 16)));
    for (int k = 0; k < 4; ++k) file[24 + k] = static_cast<std::uint8_t>(crc >> (8 * k));
  }
};

inline std::vector<std::uint8_t> spec_file(const MotionLibrary& lib, std::uint32_t version = 2) {
  SpecWriter w;
  w.file(lib, version);
  return w.bytes;
}

}  // namespace helix::library::reference
