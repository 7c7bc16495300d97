// Atomic writes and bounded reads: the bytes come back exactly, a failed write leaves the old
// file whole and no temporary behind, a process killed (SIGKILL) while writing leaves the old
// file or the new one, and a device, a folder or an oversized file is refused before it is read.
#include "config/atomic_file.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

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

// What `helix-library-server --save` relies on: a child rewrites the file in a loop, alternately
// with two contents of different sizes, and is killed with SIGKILL at 40 moments spread over a
// write; each time the file is exactly one of the two. Some kills land with a temporary file
// present, i.e. in the middle of a write.
TEST(AtomicFile, AKillDuringAWriteLeavesTheOldOrTheNewFile) {
  const fs::path dir = fresh_dir("kill");
  const std::string path = (dir / "library.helixlib").string();
  const std::vector<std::uint8_t> a(3u << 20, 'a');
  const std::vector<std::uint8_t> b(2u << 20, 'b');
  write_file_atomically(path, a);
  int mid_write = 0;
  for (int i = 0; i < 40; ++i) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      for (int k = 0;; ++k) write_file_atomically(path, k % 2 == 0 ? b : a);
    }
    std::this_thread::sleep_for(std::chrono::microseconds(500 + 700 * i));
    ASSERT_EQ(::kill(child, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    const auto bytes = read_binary_file(path, 4u << 20);
    EXPECT_TRUE(bytes == a || bytes == b) << "kill " << i << ": " << bytes.size() << " bytes";
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path().string() != path) {
        ++mid_write;
        fs::remove(entry.path());  // the temporary of the killed write: garbage, not the file
      }
    }
  }
  EXPECT_GT(mid_write, 0) << "no kill landed during a write: the test did not test";
  std::printf("%d of 40 kills landed during a write\n", mid_write);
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
