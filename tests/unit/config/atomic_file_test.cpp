// Atomic writes and bounded reads: the bytes come back exactly, a failed write leaves the old
// file whole and no temporary behind, and a device, a folder or an oversized file is refused
// before it is read.
#include "config/atomic_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using helix::config::FileError;
using helix::config::read_binary_file;
using helix::config::write_file_atomically;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("helix-atomic-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string error_of(const auto& call) {
  try {
    call();
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

TEST(AtomicFile, BytesComeBackExactlyAndReplaceTheOld) {
  const fs::path dir = fresh_dir("roundtrip");
  const std::string path = (dir / "f.bin").string();
  const std::vector<std::uint8_t> first{0, 1, 2, 255, 10, 13};
  const std::vector<std::uint8_t> second(100000, 7);
  write_file_atomically(path, first);
  EXPECT_EQ(read_binary_file(path, 1000), first);
  write_file_atomically(path, second);
  EXPECT_EQ(read_binary_file(path, 100000), second);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1)
      << "a temporary file was left behind";
  fs::remove_all(dir);
}

TEST(AtomicFile, AFailedWriteLeavesTheOldFileWhole) {
  if (::geteuid() == 0) {
    // root writes into a read-only folder anyway: a folder that does not exist fails for everyone.
    const std::string missing = (fresh_dir("missing") / "no" / "f.bin").string();
    EXPECT_NE(error_of([&] {
                write_file_atomically(missing, std::vector<std::uint8_t>{1});
              }).find("cannot create a temporary file in its folder"),
              std::string::npos);
    return;
  }
  const fs::path dir = fresh_dir("readonly");
  const std::string path = (dir / "f.bin").string();
  write_file_atomically(path, std::vector<std::uint8_t>{1, 2, 3});
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_NE(error_of([&] {
              write_file_atomically(path, std::vector<std::uint8_t>{9});
            }).find(path + ": cannot create a temporary file"),
            std::string::npos);
  EXPECT_EQ(read_binary_file(path, 10), (std::vector<std::uint8_t>{1, 2, 3}));
  fs::permissions(dir, fs::perms::owner_all);
  fs::remove_all(dir);
}

TEST(AtomicFile, ReadsThatWouldNotEndAreRefusedFirst) {
  EXPECT_EQ(error_of([] { read_binary_file("/dev/zero", 1 << 20); }),
            "/dev/zero: not a regular file");
  const fs::path dir = fresh_dir("bounded");
  EXPECT_EQ(error_of([&] { read_binary_file(dir.string(), 1 << 20); }),
            dir.string() + ": not a regular file");
  const std::string big = (dir / "big.bin").string();
  std::ofstream(big) << std::string(2000, 'x');
  EXPECT_EQ(error_of([&] { read_binary_file(big, 1999); }), big + ": larger than 1999 bytes");
  EXPECT_EQ(read_binary_file(big, 2000).size(), 2000u);
  EXPECT_EQ(error_of([&] { read_binary_file((dir / "none").string(), 10); }),
            (dir / "none").string() + ": cannot open");
  fs::remove_all(dir);
}

}  // namespace
