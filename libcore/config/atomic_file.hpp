// Files that are never half-written or read without bound: a write through a temporary file,
// fsync and rename (a crash leaves the old file or the new one, never a mix), and a read that
// checks the file is regular and small enough before reading a byte.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace helix::config {

struct FileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Replaces `path` with `bytes` atomically (mode 0644); FileError("<path>: cannot write (<step>):
// <errno text>; the file is unchanged") on any failure, the temporary file removed.
void write_file_atomically(const std::string& path, std::span<const std::uint8_t> bytes);

// The bytes of the regular file `path`; FileError("<path>: not a regular file" | "larger than
// <max_bytes> bytes" | "cannot open") before reading anything it would not finish.
std::vector<std::uint8_t> read_binary_file(const std::string& path, std::uintmax_t max_bytes);

}  // namespace helix::config
