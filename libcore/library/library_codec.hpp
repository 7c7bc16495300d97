// The motion-library file image (section II-D's library of trims (24) and maneuvers (26-30)):
// bytes <-> MotionLibrary in the versioned, portable, checksummed format of
// docs/library-format.md. No file I/O here (library_file.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "library/motion_library.hpp"

namespace helix::library {

// An image or a file that cannot be read or written; what() starts with the file name (or
// "<memory>"), then the problem, e.g. "lynx.helixlib: truncated at byte 1234 (the file should
// have 5678 bytes)".
struct LibraryFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
  LibraryFileError(const std::string& origin, const std::string& problem)
      : std::runtime_error(origin + ": " + problem) {}
};

inline constexpr std::array<std::uint8_t, 8> kLibraryMagic = {'H', 'E', 'L', 'I',
                                                              'X', 'L', 'I', 'B'};
inline constexpr std::uint32_t kLibraryFormatVersion = 2;        // the version this build writes
inline constexpr std::uint32_t kLibraryOldestFormatVersion = 1;  // the oldest version it reads
inline constexpr std::size_t kLibraryHeaderSize = 28;            // magic, version, flags, size, CRC

// The file image of a valid library (validate_library); LibraryFileError ("<memory>: ...")
// when it is not valid.
std::vector<std::uint8_t> encode_library(const MotionLibrary& library);
// Same, `origin` prefixing the error messages.
std::vector<std::uint8_t> encode_library(const MotionLibrary& library, const std::string& origin);

// The library of a file image of any version this build reads: the header, checksum, every
// count and every value are checked (counts against the bytes left, before allocating), then
// validate_library.
MotionLibrary decode_library(std::span<const std::uint8_t> bytes);
// Same, `origin` prefixing the error messages.
MotionLibrary decode_library(std::span<const std::uint8_t> bytes, const std::string& origin);

// The checks that need only the first 28 bytes and the image size: magic, version, header
// complete, size as announced (load_library runs them before reading the rest of a file).
// `header` may be shorter than 28 bytes when the image is.
void check_library_header(std::span<const std::uint8_t> header, std::uint64_t image_size,
                          const std::string& origin);

// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320; zlib's crc32): `crc` is the CRC of the
// bytes before, so crc32(b, crc32(a)) == crc32(a followed by b).
std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0);

}  // namespace helix::library
