#include "config/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace helix::config {

namespace {
[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw FileError(path + ": " + problem);
}
}  // namespace

void write_file_atomically(const std::string& path, std::span<const std::uint8_t> bytes) {
  std::string temp = path + ".tmp-XXXXXX";
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) {
    fail(path,
         std::string("cannot create a temporary file in its folder: ") + std::strerror(errno));
  }
  const auto abandon = [&](const std::string& step) {
    const int error = errno;
    ::close(fd);
    ::unlink(temp.c_str());
    fail(path, "cannot write (" + step + "): " + std::strerror(error) + "; the file is unchanged");
  };
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n <= 0) {
      abandon("write");
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fchmod(fd, 0644) != 0) {
    abandon("chmod");
  }
  if (::fsync(fd) != 0) {
    abandon("fsync");
  }
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    fail(path,
         std::string("cannot write (close): ") + std::strerror(error) + "; the file is unchanged");
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    fail(path,
         std::string("cannot write (rename): ") + std::strerror(error) + "; the file is unchanged");
  }
  std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (folder.empty()) {
    folder = ".";
  }
  const int dir_fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0) {
    ::fsync(dir_fd);
    ::close(dir_fd);
  }
}

std::vector<std::uint8_t> read_binary_file(const std::string& path, std::uintmax_t max_bytes) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    fail(path, "not a regular file");
  }
  if (!ec && std::filesystem::is_regular_file(status)) {
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > max_bytes) {
      fail(path, "larger than " + std::to_string(max_bytes) + " bytes");
    }
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    fail(path, "cannot open");
  }
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace helix::config
