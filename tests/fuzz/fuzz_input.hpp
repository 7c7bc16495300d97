// What every harness shares: the input as text, and the repository's data files (seeds, the
// vehicle a definition names) found from the source tree.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace helix::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

inline std::span<const std::uint8_t> bytes_of(const std::uint8_t* data, std::size_t size) {
  return {data, size};
}

inline const std::string kSourceDir = HELIX_SOURCE_DIR;

// An invariant broken: reported as a crash with the reason (libFuzzer keeps the input).
[[noreturn]] void broken(const std::string& what);

}  // namespace helix::fuzz
