// The motion-library file image (docs/library-format.md) of the trims (24) and maneuvers (26-30)
// of section II-D: little-endian byte by byte, CRC-32 checked, every count bounded. Each record's
// fields are listed once (the templates below), for the Writer and the Reader alike. Writes
// version 2; reads versions 1 and 2 (version 1 repeats each trim's turn rate).
#include "library/library_codec.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include "library/validation.hpp"

namespace helix::library {
namespace {

static_assert(sizeof(int) == 4, "SolverReport ints are stored as 32-bit");
static_assert(sizeof(double) == 8 && std::numeric_limits<double>::is_iec559);

const std::string kMemoryOrigin = "<memory>";

// Fixed sizes of the encoded records (docs/library-format.md, "Records").
constexpr std::size_t kF64 = 8;
constexpr std::size_t kVec3Size = 3 * kF64;
constexpr std::size_t kEulerSize = 3 * kF64;
constexpr std::size_t kControlsSize = 4 * kF64;
constexpr std::size_t kConditionSize = 5 * kF64;
constexpr std::size_t kReportSize = 1 + 3 * 4 + 4 * kF64;
constexpr std::size_t kVerificationSize = 1 + 5 * kF64;
constexpr std::size_t kSampleSize = kF64 + 3 * kVec3Size + kEulerSize + kControlsSize + kF64;
constexpr std::size_t kTrimMinSize =
    4 + 4 + kConditionSize + 2 * kVec3Size + kEulerSize + kControlsSize + 2 * kF64 + kReportSize;
constexpr std::size_t kVersion1TrimMinSize = kTrimMinSize + kF64;  // + the turn-rate copy
constexpr std::size_t kManeuverMinSize =
    4 + 4 + 4 + 4 + kF64 + kVec3Size + 9 * kF64 + 3 * kF64 + kReportSize + kVerificationSize + 4;
static_assert(kSampleSize == 144 && kTrimMinSize == 213 && kVersion1TrimMinSize == 221 &&
              kManeuverMinSize == 234);

// Header offsets.
constexpr std::size_t kVersionOffset = 8;
constexpr std::size_t kFlagsOffset = 12;
constexpr std::size_t kSizeOffset = 16;
constexpr std::size_t kCrcOffset = 24;

constexpr std::array<std::uint32_t, 256> make_crc_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) {
      c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    }
    table[n] = c;
  }
  return table;
}
constexpr std::array<std::uint32_t, 256> kCrcTable = make_crc_table();

// Shortest text that reads back to the same double ("0.1", "nan", "-inf").
std::string shortest(double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

std::string hex32(std::uint32_t x) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "0x%08X", static_cast<unsigned>(x));
  return buffer;
}

std::uint32_t get_u32(std::span<const std::uint8_t> b, std::size_t at) {
  return std::uint32_t{b[at]} | std::uint32_t{b[at + 1]} << 8 | std::uint32_t{b[at + 2]} << 16 |
         std::uint32_t{b[at + 3]} << 24;
}

std::uint64_t get_u64(std::span<const std::uint8_t> b, std::size_t at) {
  return std::uint64_t{get_u32(b, at)} | std::uint64_t{get_u32(b, at + 4)} << 32;
}

void put_le(std::span<std::uint8_t> b, std::size_t at, std::uint64_t x, int bytes) {
  for (int k = 0; k < bytes; ++k) {
    b[at + k] = static_cast<std::uint8_t>(x >> (8 * k));
  }
}

// The CRC field's value: bytes 8..23 (version, flags, payload size) then the payload.
std::uint32_t image_crc(std::span<const std::uint8_t> image) {
  return crc32(image.subspan(kLibraryHeaderSize), crc32(image.subspan(kVersionOffset, 16)));
}

// ---------------------------------------------------------------------------------------------
// The records, field by field in file order. `io` is a Writer (const records) or a Reader
// (records to fill); the label names the field in the Reader's messages.

template <class Io, class V>
void vec3(Io& io, V& v, const char* what) {
  for (int k = 0; k < 3; ++k) {
    io.f64(v[k], what);
  }
}

template <class Io, class M>
void mat3(Io& io, M& m, const char* what) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      io.f64(m(i, j), what);
    }
  }
}

template <class Io, class E>
void euler(Io& io, E& e, const char* what) {
  io.f64(e.psi, what);
  io.f64(e.theta, what);
  io.f64(e.phi, what);
}

template <class Io, class U>
void controls(Io& io, U& u, const char* what) {
  io.f64(u.a1, what);
  io.f64(u.b1, what);
  io.f64(u.theta0_mr, what);
  io.f64(u.theta0_tr, what);
}

// The motion state a trim holds and a sample records: v_body, omega_body, attitude, controls.
struct StateLabels {
  const char* v_body;
  const char* omega_body;
  const char* attitude;
  const char* controls;
};
constexpr StateLabels kTrimState{"trim v_body", "trim omega_body", "trim attitude",
                                 "trim controls"};
constexpr StateLabels kSampleState{"sample v_body", "sample omega_body", "sample attitude",
                                   "sample controls"};

template <class Io, class X>
void state(Io& io, X& x, const StateLabels& labels) {
  vec3(io, x.v_body, labels.v_body);
  vec3(io, x.omega_body, labels.omega_body);
  euler(io, x.attitude, labels.attitude);
  controls(io, x.controls, labels.controls);
}

template <class Io, class C>
void condition(Io& io, C& c) {
  for (auto* x : {&c.speed, &c.climb_rate, &c.turn_rate, &c.altitude, &c.sideslip}) {
    io.f64(*x, "trim condition");
  }
}

template <class Io, class R>
void report(Io& io, R& r) {
  io.boolean(r.converged, "report.converged");
  for (auto* n : {&r.iterations, &r.outer_iterations, &r.grid_elements}) {
    io.i32(*n, "report");
  }
  for (auto* x : {&r.residual, &r.constraint_violation, &r.optimality, &r.solve_time}) {
    io.f64(*x, "report");
  }
}

template <class Io, class V>
void verification(Io& io, V& v) {
  io.boolean(v.passed, "verification.passed");
  for (auto* x :
       {&v.speed_error, &v.attitude_error, &v.body_rate_error, &v.track_error, &v.position_error}) {
    io.f64(*x, "verification");
  }
}

template <class Io, class T>
void trim(Io& io, T& t) {
  io.u32(t.id, "trim id");
  io.str(t.name, "trim name length");
  condition(io, t.condition);
  state(io, t, kTrimState);
  io.turn_rate_copy();  // version 1 only: condition.turn_rate again
  io.f64(t.power_required, "trim power_required");
  io.f64(t.load_factor, "trim load_factor");
  report(io, t.report);
}

template <class Io, class S>
void sample(Io& io, S& s) {
  io.f64(s.t, "sample t");
  vec3(io, s.r_local, "sample r_local");
  state(io, s, kSampleState);
  io.f64(s.load_factor, "sample load_factor");
}

template <class Io, class M>
void maneuver(Io& io, M& m) {
  io.u32(m.id, "maneuver id");
  io.str(m.name, "maneuver name length");
  io.u32(m.from_trim, "maneuver from_trim");
  io.u32(m.to_trim, "maneuver to_trim");
  io.f64(m.duration, "maneuver duration");
  vec3(io, m.delta_r_local, "maneuver delta_r_local");
  mat3(io, m.delta_rotation, "maneuver delta_rotation");
  io.f64(m.delta_chi, "maneuver delta_chi");
  io.f64(m.max_load_factor, "maneuver max_load_factor");
  io.f64(m.n_max, "maneuver n_max");
  report(io, m.report);
  verification(io, m.verification);
  io.sequence(m.samples, "sample count", kSampleSize, [&](auto& s) { sample(io, s); });
}

// The payload (docs/library-format.md, "Payload").
template <class Io, class L>
void payload(Io& io, L& library) {
  io.str(library.library_id, "library_id length");
  io.str(library.vehicle_name, "vehicle_name length");
  io.u64(library.revision, "revision");
  io.sequence(library.trims, "trim count", io.trim_min_size(), [&](auto& t) { trim(io, t); });
  io.sequence(library.maneuvers, "maneuver count", kManeuverMinSize,
              [&](auto& m) { maneuver(io, m); });
}

// ---------------------------------------------------------------------------------------------
// Encoding: every integer and double little-endian, byte by byte.

class Writer {
 public:
  explicit Writer(const std::string& origin) : origin_(origin) {}

  std::vector<std::uint8_t> bytes;

  void u32(std::uint32_t x, const char* = nullptr) {
    for (int k = 0; k < 4; ++k) {
      bytes.push_back(static_cast<std::uint8_t>(x >> (8 * k)));
    }
  }
  void u64(std::uint64_t x, const char* = nullptr) {
    for (int k = 0; k < 8; ++k) {
      bytes.push_back(static_cast<std::uint8_t>(x >> (8 * k)));
    }
  }
  void i32(int x, const char*) { u32(static_cast<std::uint32_t>(x)); }
  void boolean(bool x, const char*) { bytes.push_back(x ? 1 : 0); }
  void f64(double x, const char*) { u64(std::bit_cast<std::uint64_t>(x)); }
  // The current version keeps a trim's turn rate once, in its condition.
  void turn_rate_copy() {}
  std::size_t trim_min_size() const { return kTrimMinSize; }
  void str(const std::string& s, const char* what) {
    count(s.size(), what);
    bytes.insert(bytes.end(), s.begin(), s.end());
  }
  template <class Item, class Write>
  void sequence(const std::vector<Item>& items, const char* what, std::size_t, Write write) {
    count(items.size(), what);
    for (const Item& item : items) {
      write(item);
    }
  }

 private:
  void count(std::size_t n, const char* what) {
    if (n > std::numeric_limits<std::uint32_t>::max()) {
      throw LibraryFileError(origin_, "cannot encode: the " + std::string(what) + " " +
                                          std::to_string(n) + " does not fit the format's 32 bits");
    }
    u32(static_cast<std::uint32_t>(n));
  }

  const std::string& origin_;
};

std::size_t encoded_size(const MotionLibrary& library) {
  std::size_t size = kLibraryHeaderSize + 4 + library.library_id.size() + 4 +
                     library.vehicle_name.size() + 8 + 4 + 4;
  for (const Trim& t : library.trims) {
    size += kTrimMinSize + t.name.size();
  }
  for (const Maneuver& m : library.maneuvers) {
    size += kManeuverMinSize + m.name.size() + kSampleSize * m.samples.size();
  }
  return size;
}

// ---------------------------------------------------------------------------------------------
// Decoding.

class Reader {
 public:
  Reader(std::span<const std::uint8_t> payload, std::uint32_t version, const std::string& origin)
      : payload_(payload), version_(version), origin_(origin) {}

  // Version 1 only: the second copy of each trim's turn rate, in trim order (decode checks that
  // it equals condition.turn_rate).
  std::vector<double> turn_rate_copies;

  std::size_t remaining() const { return payload_.size() - pos_; }
  std::size_t file_offset() const { return kLibraryHeaderSize + pos_; }

  void u32(std::uint32_t& x, const char* what) {
    need(4, what);
    x = get_u32(payload_, pos_);
    pos_ += 4;
  }
  void u64(std::uint64_t& x, const char* what) {
    need(8, what);
    x = get_u64(payload_, pos_);
    pos_ += 8;
  }
  void i32(int& x, const char* what) {
    std::uint32_t bits = 0;
    u32(bits, what);
    x = static_cast<int>(static_cast<std::int32_t>(bits));
  }
  void f64(double& x, const char* what) {
    std::uint64_t bits = 0;
    u64(bits, what);
    x = std::bit_cast<double>(bits);
  }
  void boolean(bool& x, const char* what) {
    const std::size_t at = file_offset();
    need(1, what);
    const std::uint8_t byte = payload_[pos_++];
    if (byte > 1) {
      throw LibraryFileError(origin_, "invalid value " + std::to_string(byte) +
                                          " for the boolean " + what + " at byte " +
                                          std::to_string(at) + " (0 or 1)");
    }
    x = byte == 1;
  }
  void turn_rate_copy() {
    if (version_ != 1) {
      return;
    }
    double copy = 0.0;
    f64(copy, "trim turn_rate");
    turn_rate_copies.push_back(copy);
  }
  std::size_t trim_min_size() const { return version_ == 1 ? kVersion1TrimMinSize : kTrimMinSize; }
  void str(std::string& s, const char* what) {
    const std::size_t n = count(what, 1);
    s.assign(reinterpret_cast<const char*>(payload_.data() + pos_), n);
    pos_ += n;
  }
  // A count of elements of at least `element_size` bytes each, checked against the bytes left
  // before the elements are allocated.
  template <class Item, class Read>
  void sequence(std::vector<Item>& items, const char* what, std::size_t element_size, Read read) {
    items.resize(count(what, element_size));
    for (Item& item : items) {
      read(item);
    }
  }

 private:
  std::size_t count(const char* what, std::size_t element_size) {
    const std::size_t at = file_offset();
    std::uint32_t n32 = 0;
    u32(n32, what);
    const std::uint64_t n = n32;
    if (n * element_size > remaining()) {
      throw LibraryFileError(origin_, "implausible " + std::string(what) + " " + std::to_string(n) +
                                          " at byte " + std::to_string(at) + ": " +
                                          std::to_string(remaining()) +
                                          " bytes are left and each element needs at least " +
                                          std::to_string(element_size));
    }
    return static_cast<std::size_t>(n);
  }

  void need(std::size_t n, const char* what) {
    if (remaining() < n) {
      throw LibraryFileError(
          origin_, "truncated at byte " + std::to_string(kLibraryHeaderSize + payload_.size()) +
                       " (reading " + what + " at byte " + std::to_string(file_offset()) + ")");
    }
  }

  std::span<const std::uint8_t> payload_;
  std::size_t pos_ = 0;
  std::uint32_t version_;
  const std::string& origin_;
};

// A version-1 file stores each trim's turn rate twice; the copies must agree (== on doubles; two
// NaNs are left to validate_library, which rejects them).
void check_turn_rate_copies(const MotionLibrary& library, const std::vector<double>& copies,
                            const std::string& origin) {
  for (std::size_t i = 0; i < copies.size(); ++i) {
    const Trim& t = library.trims[i];
    const double rate = t.condition.turn_rate;
    if (copies[i] != rate && !(std::isnan(copies[i]) && std::isnan(rate))) {
      throw LibraryFileError(origin, record_label("trims", i, t.id, t.name) +
                                         ": the version-1 copy of the turn " + "rate, " +
                                         shortest(copies[i]) +
                                         ", differs from condition.turn_rate " + shortest(rate));
    }
  }
}

MotionLibrary decode(std::span<const std::uint8_t> bytes, const std::string& origin) {
  check_library_header(bytes.first(std::min(bytes.size(), kLibraryHeaderSize)), bytes.size(),
                       origin);
  const std::uint32_t stored_crc = get_u32(bytes, kCrcOffset);
  const std::uint32_t computed_crc = image_crc(bytes);
  if (stored_crc != computed_crc) {
    throw LibraryFileError(origin, "checksum mismatch (CRC-32 stored " + hex32(stored_crc) +
                                       ", computed " + hex32(computed_crc) +
                                       "): the file is corrupt");
  }
  const std::uint32_t flags = get_u32(bytes, kFlagsOffset);
  if (flags != 0) {
    throw LibraryFileError(origin,
                           "unsupported flags " + hex32(flags) + " (this build knows none)");
  }

  Reader r(bytes.subspan(kLibraryHeaderSize), get_u32(bytes, kVersionOffset), origin);
  MotionLibrary library;
  payload(r, library);
  if (r.remaining() != 0) {
    throw LibraryFileError(origin, std::to_string(r.remaining()) +
                                       " unexpected bytes after the library at byte " +
                                       std::to_string(r.file_offset()));
  }
  check_turn_rate_copies(library, r.turn_rate_copies, origin);
  const std::vector<std::string> problems = validate_library(library);
  if (!problems.empty()) {
    throw LibraryFileError(origin, "invalid library: " + summarize_problems(problems));
  }
  return library;
}

}  // namespace

std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc) {
  std::uint32_t c = crc ^ 0xFFFFFFFFu;
  for (const std::uint8_t b : bytes) {
    c = kCrcTable[(c ^ b) & 0xFFu] ^ (c >> 8);
  }
  return c ^ 0xFFFFFFFFu;
}

void check_library_header(std::span<const std::uint8_t> header, std::uint64_t image_size,
                          const std::string& origin) {
  const std::size_t magic_bytes = std::min<std::size_t>(header.size(), kLibraryMagic.size());
  if (!std::equal(header.begin(), header.begin() + magic_bytes, kLibraryMagic.begin())) {
    throw LibraryFileError(
        origin, "bad magic: not a helix motion-library file (it should start with \"HELIXLIB\")");
  }
  if (image_size < kFlagsOffset) {
    throw LibraryFileError(origin, "truncated at byte " + std::to_string(image_size) +
                                       " (the header is " + std::to_string(kLibraryHeaderSize) +
                                       " bytes)");
  }
  const std::uint32_t version = get_u32(header, kVersionOffset);
  if (version < kLibraryOldestFormatVersion || version > kLibraryFormatVersion) {
    throw LibraryFileError(origin, "unsupported format version " + std::to_string(version) +
                                       " (this build reads versions " +
                                       std::to_string(kLibraryOldestFormatVersion) + " to " +
                                       std::to_string(kLibraryFormatVersion) + ")");
  }
  if (image_size < kLibraryHeaderSize) {
    throw LibraryFileError(origin, "truncated at byte " + std::to_string(image_size) +
                                       " (the header is " + std::to_string(kLibraryHeaderSize) +
                                       " bytes)");
  }
  const std::uint64_t payload_size = get_u64(header, kSizeOffset);
  const std::uint64_t present = image_size - kLibraryHeaderSize;
  if (payload_size > present) {
    const std::string expected =
        payload_size > std::numeric_limits<std::uint64_t>::max() - kLibraryHeaderSize
            ? "more than 2^64"
            : std::to_string(payload_size + kLibraryHeaderSize);
    throw LibraryFileError(origin, "truncated at byte " + std::to_string(image_size) +
                                       " (the header announces " + expected + " bytes)");
  }
  if (payload_size < present) {
    throw LibraryFileError(
        origin, std::to_string(present - payload_size) + " unexpected bytes after byte " +
                    std::to_string(payload_size + kLibraryHeaderSize) + " (end of the payload)");
  }
}

std::vector<std::uint8_t> encode_library(const MotionLibrary& library, const std::string& origin) {
  const std::vector<std::string> problems = validate_library(library);
  if (!problems.empty()) {
    throw LibraryFileError(origin,
                           "cannot encode an invalid library: " + summarize_problems(problems));
  }
  Writer w(origin);
  w.bytes.reserve(encoded_size(library));
  w.bytes.insert(w.bytes.end(), kLibraryMagic.begin(), kLibraryMagic.end());
  w.u32(kLibraryFormatVersion);
  w.u32(0);  // flags
  w.u64(0);  // payload size, set below
  w.u32(0);  // CRC-32, set below
  payload(w, library);

  std::vector<std::uint8_t>& bytes = w.bytes;
  put_le(bytes, kSizeOffset, bytes.size() - kLibraryHeaderSize, 8);
  put_le(bytes, kCrcOffset, image_crc(bytes), 4);
  return bytes;
}

std::vector<std::uint8_t> encode_library(const MotionLibrary& library) {
  return encode_library(library, kMemoryOrigin);
}

MotionLibrary decode_library(std::span<const std::uint8_t> bytes) {
  return decode(bytes, kMemoryOrigin);
}

MotionLibrary decode_library(std::span<const std::uint8_t> bytes, const std::string& origin) {
  return decode(bytes, origin);
}

}  // namespace helix::library
