// The motion-library file on disk (docs/library-format.md, "Safe to write"): an atomic save
// through a temporary file and fsync, and a load that checks the header before reading the rest.
#include "library/library_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include "config/atomic_file.hpp"

namespace helix::library {
namespace {

std::string errno_text(int error) { return std::strerror(error); }

}  // namespace

void save_library(const MotionLibrary& library, const std::string& path) {
  const std::vector<std::uint8_t> bytes = encode_library(library, path);
  try {
    config::write_file_atomically(path, bytes);
  } catch (const config::FileError& e) {
    throw LibraryFileError(e.what());
  }
}

MotionLibrary load_library(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    throw LibraryFileError(path, "cannot open: " + errno_text(errno));
  }
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};
  struct stat info {};
  if (::fstat(fd, &info) != 0) {
    throw LibraryFileError(path, "cannot stat: " + errno_text(errno));
  }
  if (!S_ISREG(info.st_mode)) {
    throw LibraryFileError(path, "not a regular file");
  }
  const auto file_size = static_cast<std::uint64_t>(info.st_size);

  const auto read_at_most = [&](std::uint8_t* data, std::size_t size) {
    std::size_t done = 0;
    while (done < size) {
      const ssize_t n = ::read(fd, data + done, size - done);
      if (n < 0 && errno == EINTR) {
        continue;
      }
      if (n < 0) {
        throw LibraryFileError(path, "cannot read: " + errno_text(errno));
      }
      if (n == 0) {
        break;
      }
      done += static_cast<std::size_t>(n);
    }
    return done;
  };

  // The header first: a wrong or truncated file is rejected before the rest is read.
  std::array<std::uint8_t, kLibraryHeaderSize> header{};
  const std::size_t header_size =
      read_at_most(header.data(), std::min<std::uint64_t>(file_size, kLibraryHeaderSize));
  if (header_size != std::min<std::uint64_t>(file_size, kLibraryHeaderSize)) {
    throw LibraryFileError(path, "changed while being read");
  }
  check_library_header(std::span(header).first(header_size), file_size, path);

  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(file_size));
  std::copy(header.begin(), header.end(), bytes.begin());
  const std::size_t rest = bytes.size() - kLibraryHeaderSize;
  std::uint8_t extra = 0;
  if (read_at_most(bytes.data() + kLibraryHeaderSize, rest) != rest ||
      read_at_most(&extra, 1) != 0) {
    throw LibraryFileError(path, "changed while being read");
  }
  return decode_library(bytes, path);
}

}  // namespace helix::library
