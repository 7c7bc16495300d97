// The library file of docs/library-format.md: exact round trips, the byte layout against the
// document, the CRC-32 check value, version-1 files still read, and clear errors (never a crash,
// never a huge allocation) for truncated, corrupt, foreign, future-version and invalid files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <new>
#include <span>
#include <string>
#include <vector>

#include "fixtures.hpp"
#include "library/library_file.hpp"
#include "reference.hpp"

// Every non-aligned operator new of the test binary, recording the largest request while
// g_track is set: the loader must not allocate for a count it has not checked.
namespace {
std::atomic<bool> g_track{false};
std::atomic<std::size_t> g_largest{0};

void* allocate(std::size_t n) {
  if (g_track.load(std::memory_order_relaxed)) {
    std::size_t seen = g_largest.load(std::memory_order_relaxed);
    while (n > seen && !g_largest.compare_exchange_weak(seen, n)) {
    }
  }
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace helix::library {
namespace {

using Bytes = std::vector<std::uint8_t>;
using reference::spec_file;
using reference::SpecWriter;

// The message of the LibraryFileError that `f` throws ("" and a test failure if none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const LibraryFileError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a LibraryFileError: " << e.what();
    return "";
  }
  ADD_FAILURE() << "no error";
  return "";
}

std::string decode_error(const Bytes& bytes, const std::string& origin = "x.helixlib") {
  return error_of([&] { decode_library(bytes, origin); });
}

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "in: " << (text)

void put_u32(Bytes& b, std::size_t at, std::uint32_t x) {
  for (int k = 0; k < 4; ++k) b[at + k] = static_cast<std::uint8_t>(x >> (8 * k));
}

void put_f64(Bytes& b, std::size_t at, double x) {
  const auto bits = std::bit_cast<std::uint64_t>(x);
  for (int k = 0; k < 8; ++k) b[at + k] = static_cast<std::uint8_t>(bits >> (8 * k));
}

Bytes as_bytes(const std::string& s) { return Bytes(s.begin(), s.end()); }

// A fresh, empty folder for file tests, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("helix_library_test_" + std::string(info->test_suite_name()) + "_" + info->name() +
             "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(path_)) {
      names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  std::filesystem::path path_;
};

void write_file(const std::string& path, const Bytes& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

Bytes read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// ---------------------------------------------------------------------------------------------

TEST(Crc32, StandardCheckValue) {
  EXPECT_EQ(crc32(as_bytes("123456789")), 0xCBF43926u);
  EXPECT_EQ(crc32(Bytes{}), 0x00000000u);
  EXPECT_EQ(crc32(as_bytes("The quick brown fox jumps over the lazy dog")), 0x414FA339u);
}

TEST(Crc32, ChainsAndMatchesTheBitwiseDefinition) {
  Bytes data(4099);
  std::uint32_t lcg = 12345;
  for (auto& b : data) {
    lcg = lcg * 1664525u + 1013904223u;
    b = static_cast<std::uint8_t>(lcg >> 24);
  }
  const std::span<const std::uint8_t> all(data);
  EXPECT_EQ(crc32(all), reference::bitwise_crc32(all));
  EXPECT_EQ(crc32(all.subspan(1000), crc32(all.first(1000))), crc32(all));
}

TEST(Layout, EmptyLibraryByteByByte) {
  MotionLibrary lib;
  lib.library_id = "ab";
  lib.vehicle_name = "c";
  lib.revision = 0x0102030405060708u;
  // docs/library-format.md, "Example: an empty library"; CRC from zlib.crc32 of bytes 8..23 and
  // 28..54.
  const Bytes expected = {
      0x48, 0x45, 0x4C, 0x49, 0x58, 0x4C, 0x49, 0x42,  // "HELIXLIB"
      0x02, 0x00, 0x00, 0x00,                          // version 2
      0x00, 0x00, 0x00, 0x00,                          // flags
      0x1B, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // payload size 27
      0x0E, 0x52, 0x37, 0x6E,                          // CRC-32 0x6E37520E
      0x02, 0x00, 0x00, 0x00, 'a',  'b',               // library_id
      0x01, 0x00, 0x00, 0x00, 'c',                     // vehicle_name
      0x08, 0x07, 0x06, 0x05, 0x04, 0x03, 0x02, 0x01,  // revision
      0x00, 0x00, 0x00, 0x00,                          // trims
      0x00, 0x00, 0x00, 0x00,                          // maneuvers
  };
  EXPECT_EQ(encode_library(lib), expected);
  EXPECT_EQ(decode_library(expected), lib);
}

TEST(Layout, OneTrimByteByByte) {
  MotionLibrary lib;
  Trim t;
  t.id = 0x0A0B0C0D;
  t.name = "h";
  t.condition.speed = 1.0;        // 3FF0000000000000
  t.condition.climb_rate = -2.0;  // C000000000000000
  lib.trims = {t};
  const Bytes file = encode_library(lib);
  ASSERT_EQ(file.size(), 28u + 4 + 4 + 8 + 4 + (213 + 1) + 4);
  const Bytes trim_start = {0x01, 0x00, 0x00, 0x00,                           // 1 trim
                            0x0D, 0x0C, 0x0B, 0x0A,                           // id
                            0x01, 0x00, 0x00, 0x00, 'h',                      // name
                            0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF0, 0x3F,   // speed 1.0
                            0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xC0};  // climb_rate -2.0
  EXPECT_TRUE(std::equal(trim_start.begin(), trim_start.end(), file.begin() + 44));
  // load_factor 1.0 just before the 45-byte report, whose first byte is `converged` = 0.
  const std::size_t report = file.size() - 4 - 45;
  EXPECT_EQ(Bytes(file.begin() + report - 8, file.begin() + report + 1),
            (Bytes{0, 0, 0, 0, 0, 0, 0xF0, 0x3F, 0x00}));
}

TEST(Layout, MatchesTheDocumentedLayout) {
  const MotionLibrary lib = fixtures::awkward_library();
  EXPECT_EQ(encode_library(lib), spec_file(lib));
  EXPECT_EQ(encode_library(fixtures::small_library()), spec_file(fixtures::small_library()));
  EXPECT_EQ(encode_library(MotionLibrary{}), spec_file(MotionLibrary{}));
}

TEST(RoundTrip, AwkwardValuesBitExact) {
  const MotionLibrary lib = fixtures::awkward_library();
  const MotionLibrary back = decode_library(encode_library(lib));
  EXPECT_EQ(back, lib);
  // == cannot see the sign of zero; the documented writer's bytes compare every bit.
  EXPECT_EQ(spec_file(back), spec_file(lib));
  EXPECT_TRUE(std::signbit(back.trims[0].v_body.x()));
  EXPECT_TRUE(std::signbit(back.maneuvers[0].delta_rotation(0, 2)));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(back.trims[0].load_factor), 1u);  // denorm_min
  EXPECT_EQ(back.maneuvers[1].duration, 0.30000000000000004);
  EXPECT_EQ(back.trims[1].name, fixtures::long_utf8_name());
  EXPECT_EQ(back.trims[0].name, "");
  EXPECT_TRUE(back.maneuvers[0].samples.empty());
  EXPECT_EQ(back.maneuvers[1].samples.size(), 4u);
}

TEST(RoundTrip, EmptyLibrary) {
  const MotionLibrary empty;
  const Bytes file = encode_library(empty);
  EXPECT_EQ(file.size(), 28u + 4 + 4 + 8 + 4 + 4);
  EXPECT_EQ(decode_library(file), empty);
}

TEST(RoundTrip, EveryFieldIsStored) {
  const MotionLibrary base = fixtures::awkward_library();
  const Bytes base_file = encode_library(base);
  for (const auto& [field, mutate] : fixtures::field_mutations()) {
    MotionLibrary changed = base;
    mutate(changed);
    const Bytes file = encode_library(changed);
    EXPECT_NE(file, base_file) << field;
    const MotionLibrary back = decode_library(file);
    EXPECT_EQ(back, changed) << field;
    EXPECT_FALSE(back == base) << field;
  }
}

TEST(RoundTrip, SignOfZeroIsKept) {
  MotionLibrary lib = fixtures::small_library();
  lib.trims[0].power_required = 0.0;
  const Bytes positive = encode_library(lib);
  lib.trims[0].power_required = -0.0;
  const Bytes negative = encode_library(lib);
  EXPECT_NE(positive, negative);
  EXPECT_TRUE(std::signbit(decode_library(negative).trims[0].power_required));
  EXPECT_FALSE(std::signbit(decode_library(positive).trims[0].power_required));
}

TEST(File, SaveAndLoad) {
  const TempDir dir;
  const std::string path = dir.file("lynx.helixlib");
  const MotionLibrary lib = fixtures::awkward_library();
  save_library(lib, path);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"lynx.helixlib"});  // no temporary left
  EXPECT_EQ(read_file(path), spec_file(lib));
  const MotionLibrary back = load_library(path);
  EXPECT_EQ(back, lib);
  EXPECT_EQ(spec_file(back), spec_file(lib));

  save_library(MotionLibrary{}, path);  // replaces
  EXPECT_EQ(load_library(path), MotionLibrary{});
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"lynx.helixlib"});
}

TEST(File, FailedSaveLeavesTheOldFile) {
  const TempDir dir;
  const std::string path = dir.file("lib.helixlib");
  const MotionLibrary good = fixtures::small_library();
  save_library(good, path);
  MotionLibrary bad = good;
  bad.maneuvers[0].duration = std::numeric_limits<double>::quiet_NaN();
  const std::string message = error_of([&] { save_library(bad, path); });
  EXPECT_CONTAINS(message, path);
  EXPECT_CONTAINS(message, "duration is nan");
  EXPECT_EQ(load_library(path), good);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"lib.helixlib"});
}

TEST(File, UnwritableAndUnreadablePaths) {
  const TempDir dir;
  const std::string nowhere = dir.file("missing_folder/lib.helixlib");
  EXPECT_CONTAINS(error_of([&] { save_library(MotionLibrary{}, nowhere); }), nowhere);
  EXPECT_CONTAINS(error_of([&] { load_library(nowhere); }), nowhere + ": cannot open");
  EXPECT_CONTAINS(error_of([&] { load_library(dir.file("")); }), "not a regular file");
  const std::string empty = dir.file("empty.helixlib");
  write_file(empty, {});
  EXPECT_CONTAINS(error_of([&] { load_library(empty); }), empty + ": truncated at byte 0");
}

TEST(Errors, TruncatedAtEveryLength) {
  const Bytes file = encode_library(fixtures::small_library());
  ASSERT_GT(file.size(), 900u);
  for (std::size_t n = 0; n < file.size(); ++n) {
    const Bytes cut(file.begin(), file.begin() + n);
    const std::string message = decode_error(cut);
    EXPECT_CONTAINS(message, "x.helixlib: truncated at byte " + std::to_string(n) + " ");
  }
}

TEST(Errors, TruncatedFilesOnDisk) {
  const TempDir dir;
  const Bytes file = encode_library(fixtures::small_library());
  const std::string path = dir.file("cut.helixlib");
  for (std::size_t n : {std::size_t{0}, std::size_t{5}, std::size_t{8}, std::size_t{11},
                        std::size_t{27}, std::size_t{28}, std::size_t{400}, file.size() - 1}) {
    write_file(path, Bytes(file.begin(), file.begin() + n));
    EXPECT_CONTAINS(error_of([&] { load_library(path); }),
                    path + ": truncated at byte " + std::to_string(n));
  }
}

TEST(Errors, EverySingleBitFlip) {
  const Bytes file = encode_library(fixtures::small_library());
  for (std::size_t at = 0; at < file.size(); ++at) {
    for (int bit = 0; bit < 8; ++bit) {
      Bytes bad = file;
      bad[at] ^= static_cast<std::uint8_t>(1u << bit);
      const std::string message = decode_error(bad);
      SCOPED_TRACE("byte " + std::to_string(at) + " bit " + std::to_string(bit));
      if (at < 8) {
        EXPECT_CONTAINS(message, "bad magic");
      } else if (at < 12) {
        EXPECT_CONTAINS(message, "unsupported format version");
      } else if (at >= 16 && at < 24) {  // the payload size
        EXPECT_TRUE(message.find("truncated") != std::string::npos ||
                    message.find("unexpected bytes") != std::string::npos)
            << message;
      } else {  // flags, CRC, payload
        EXPECT_CONTAINS(message, "checksum mismatch");
      }
    }
  }
}

TEST(Errors, WrongMagic) {
  Bytes file = encode_library(fixtures::small_library());
  file[7] = 'C';
  EXPECT_CONTAINS(decode_error(file), "x.helixlib: bad magic");
  const Bytes png = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A, 0, 0, 0, 0x0D};
  EXPECT_CONTAINS(decode_error(png), "bad magic");
  EXPECT_CONTAINS(decode_error(as_bytes("HELIX")), "truncated at byte 5");  // a prefix
  EXPECT_CONTAINS(decode_error(as_bytes("HELP")), "bad magic");
  EXPECT_CONTAINS(error_of([&] { decode_library(png); }), "<memory>: bad magic");
}

TEST(Errors, FutureVersion) {
  Bytes file = encode_library(fixtures::small_library());
  put_u32(file, 8, 3);
  SpecWriter::reseal(file);
  EXPECT_CONTAINS(decode_error(file),
                  "x.helixlib: unsupported format version 3 (this build reads versions 1 to 2)");
  put_u32(file, 8, 0);
  SpecWriter::reseal(file);
  EXPECT_CONTAINS(decode_error(file), "unsupported format version 0");
  // A future version may have a shorter header: reported as a version problem, not a truncation.
  const Bytes short_future = {'H', 'E', 'L', 'I', 'X', 'L', 'I', 'B', 7, 0, 0, 0};
  EXPECT_CONTAINS(decode_error(short_future), "unsupported format version 7");
}

TEST(Errors, UnknownFlags) {
  Bytes file = encode_library(fixtures::small_library());
  put_u32(file, 12, 0x00000004);
  SpecWriter::reseal(file);
  EXPECT_CONTAINS(decode_error(file), "unsupported flags 0x00000004");
}

TEST(Errors, TrailingBytes) {
  Bytes file = encode_library(fixtures::small_library());
  file.push_back(0);
  EXPECT_CONTAINS(decode_error(file), "1 unexpected bytes after byte");
  // Announced in the header and checksummed, but not part of the library.
  const std::uint64_t payload = file.size() - 28;
  for (int k = 0; k < 8; ++k) file[16 + k] = static_cast<std::uint8_t>(payload >> (8 * k));
  SpecWriter::reseal(file);
  EXPECT_CONTAINS(decode_error(file), "1 unexpected bytes after the library");
}

TEST(Errors, AbsurdCountsAreRejectedBeforeAllocating) {
  SpecWriter spec;
  spec.file(fixtures::small_library());
  for (const char* label :
       {"library_id", "vehicle_name", "trim_count", "trims[0].name", "trims[1].name",
        "maneuver_count", "maneuvers[0].name", "maneuvers[0].sample_count"}) {
    for (std::uint32_t count : {0xFFFFFFFFu, 0x7FFFFFFFu, 0x01000000u}) {
      SCOPED_TRACE(std::string(label) + " = " + std::to_string(count));
      Bytes bad = spec.bytes;
      put_u32(bad, spec.offsets.at(label), count);
      SpecWriter::reseal(bad);
      g_largest = 0;
      g_track = true;
      const std::string message = decode_error(bad);
      g_track = false;
      EXPECT_CONTAINS(message, "implausible");
      EXPECT_CONTAINS(message,
                      std::to_string(count) + " at byte " + std::to_string(spec.offsets.at(label)));
      EXPECT_LT(g_largest.load(), std::size_t{16384}) << message;
    }
  }
}

TEST(Errors, CountsThatFitAreNotImplausible) {
  SpecWriter spec;
  spec.file(fixtures::small_library());
  Bytes bad = spec.bytes;
  put_u32(bad, spec.offsets.at("maneuvers[0].sample_count"), 1);  // one sample too few
  SpecWriter::reseal(bad);
  EXPECT_CONTAINS(decode_error(bad), "unexpected bytes after the library");
  put_u32(bad, spec.offsets.at("maneuvers[0].sample_count"), 3);  // one too many
  SpecWriter::reseal(bad);
  const std::string message = decode_error(bad);
  EXPECT_TRUE(message.find("truncated") != std::string::npos ||
              message.find("implausible") != std::string::npos)
      << message;
}

TEST(Errors, InvalidValues) {
  SpecWriter spec;
  spec.file(fixtures::small_library());
  const auto with = [&](auto edit) {
    Bytes bad = spec.bytes;
    edit(bad);
    SpecWriter::reseal(bad);
    return decode_error(bad);
  };
  const std::string nan = with([&](Bytes& b) {
    put_f64(b, spec.offsets.at("maneuvers[0].duration"), std::numeric_limits<double>::quiet_NaN());
  });
  EXPECT_CONTAINS(nan,
                  "x.helixlib: invalid library: maneuvers[0] (id 1 \"a->b\"): duration is nan");
  const std::string rotation =
      with([&](Bytes& b) { put_f64(b, spec.offsets.at("maneuvers[0].delta_rotation"), 2.0); });
  EXPECT_CONTAINS(rotation, "delta_rotation is not a rotation");
  const std::string dangling =
      with([&](Bytes& b) { put_u32(b, spec.offsets.at("maneuvers[0].from_trim"), 99); });
  EXPECT_CONTAINS(dangling, "from_trim 99 is not a trim of the library (dangling trim id)");
  const std::string duplicate =
      with([&](Bytes& b) { put_u32(b, spec.offsets.at("trims[1].id"), 1); });
  EXPECT_CONTAINS(duplicate, "duplicate trim id 1");
  const std::string boolean =
      with([&](Bytes& b) { b[spec.offsets.at("trims[1].report.converged")] = 2; });
  EXPECT_CONTAINS(boolean, "invalid value 2 for the boolean report.converged at byte " +
                               std::to_string(spec.offsets.at("trims[1].report.converged")));
  const std::string passed =
      with([&](Bytes& b) { b[spec.offsets.at("maneuvers[0].verification.passed")] = 0xFF; });
  EXPECT_CONTAINS(passed, "invalid value 255 for the boolean verification.passed");
  const std::string infinite = with([&](Bytes& b) {
    put_f64(b, spec.offsets.at("maneuvers[0].samples[1].t"),
            std::numeric_limits<double>::infinity());
  });
  EXPECT_CONTAINS(infinite, "samples[1]: t is inf");
  const std::string name = with([&](Bytes& b) { b[spec.offsets.at("trims[0].name") + 4] = 0xFF; });
  EXPECT_CONTAINS(name, "name is not valid UTF-8");
}

// Version 1 (docs/library-format.md, "Versioning"), e.g. a library cached before version 2,
// written here by the independent writer of reference.hpp.
TEST(Version1, OldFilesStillLoadBitExact) {
  for (const MotionLibrary& lib : {fixtures::awkward_library(), fixtures::small_library()}) {
    const Bytes old = spec_file(lib, 1);
    ASSERT_EQ(old.size(), spec_file(lib).size() + 8 * lib.trims.size());
    const MotionLibrary back = decode_library(old);
    EXPECT_EQ(back, lib);
    EXPECT_EQ(spec_file(back), spec_file(lib));       // every bit, -0.0 included
    EXPECT_EQ(encode_library(back), spec_file(lib));  // written back as version 2
  }
  const TempDir dir;
  const std::string path = dir.file("cached-v1.helixlib");
  write_file(path, spec_file(fixtures::awkward_library(), 1));
  EXPECT_EQ(load_library(path), fixtures::awkward_library());
}

TEST(Version1, TurnRateCopiesMustAgree) {
  SpecWriter spec;
  spec.file(fixtures::small_library(), 1);
  const auto with_copy = [&](double copy) {
    Bytes file = spec.bytes;
    put_f64(file, spec.offsets.at("trims[1].turn_rate_copy"), copy);
    SpecWriter::reseal(file);
    return file;
  };
  EXPECT_EQ(decode_error(with_copy(0.1)),
            "x.helixlib: trims[1] (id 2 \"b\"): the version-1 copy of the turn rate, 0.1, differs "
            "from condition.turn_rate 0");
  EXPECT_CONTAINS(decode_error(with_copy(std::numeric_limits<double>::quiet_NaN())),
                  "the version-1 copy of the turn rate, nan, differs");
  EXPECT_EQ(decode_library(with_copy(-0.0)), fixtures::small_library());  // -0.0 == 0.0
}

TEST(Version1, TruncationsAndCountsUseTheVersion1Layout) {
  SpecWriter spec;
  spec.file(fixtures::small_library(), 1);
  for (std::size_t n = 0; n < spec.bytes.size(); ++n) {
    const Bytes cut(spec.bytes.begin(), spec.bytes.begin() + n);
    EXPECT_CONTAINS(decode_error(cut), "x.helixlib: truncated at byte " + std::to_string(n) + " ");
  }
  Bytes bad = spec.bytes;
  put_u32(bad, spec.offsets.at("trim_count"), 1000);
  SpecWriter::reseal(bad);
  EXPECT_CONTAINS(decode_error(bad), "implausible trim count 1000");
  EXPECT_CONTAINS(decode_error(bad), "each element needs at least 221");
}

TEST(Errors, EncodeRefusesInvalidLibraries) {
  MotionLibrary lib = fixtures::small_library();
  lib.maneuvers[0].to_trim = 3;
  EXPECT_CONTAINS(error_of([&] { encode_library(lib); }),
                  "<memory>: cannot encode an invalid library: maneuvers[0]");
  lib.maneuvers[0].to_trim = 2;
  lib.trims[0].v_body.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_CONTAINS(error_of([&] { encode_library(lib); }), "v_body.x is nan");
}

}  // namespace
}  // namespace helix::library
