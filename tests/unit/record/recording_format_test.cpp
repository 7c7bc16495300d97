// The recording format (docs/recording.md): records come back bit for bit, the header bytes are
// the documented layout, a file cut anywhere in its last record (a kill) or ending in bytes the
// file system never wrote loses that record only, with a warning naming the byte; a file that is
// not a recording of this version is refused naming the file.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "recording_format.hpp"

namespace helix::record {
namespace {

class RecordingFormat : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("helix-recording-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    header_.start_ns = 1765792800123456789;
    header_.domain_id = 42;
    header_.topics = {{"helix/vehicle_state", "helix::VehicleState", 3},
                      {"helix/imu", "helix::ImuSample", 3},
                      {"helix/planned_trajectory", "helix::PlannedTrajectory", 3}};
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // Records with distinct times and payloads: empty, small, 100 kB (a plan).
  std::vector<Record> sample_records() const {
    std::vector<Record> records;
    for (std::uint32_t i = 0; i < 7; ++i) {
      Record r;
      r.topic = i % 3;
      r.receive_ns = header_.start_ns + 1000003 * i;
      r.source_ns = -5 + static_cast<std::int64_t>(i) * 977;
      const std::size_t size = i == 0 ? 0 : i == 5 ? 100000 : 17 * i;
      for (std::size_t k = 0; k < size; ++k) {
        r.payload.push_back(static_cast<std::uint8_t>((k * 31 + i) & 0xFF));
      }
      records.push_back(r);
    }
    return records;
  }

  void write(const std::string& file, const std::vector<Record>& records) const {
    RecordingWriter w(file, header_);
    ASSERT_TRUE(w.ok()) << w.reason;
    for (const Record& r : records) {
      ASSERT_TRUE(w.append(r.topic, r.receive_ns, r.source_ns, r.payload)) << w.reason;
    }
    ASSERT_TRUE(w.close()) << w.reason;
    EXPECT_EQ(w.bytes_written(), std::filesystem::file_size(file));
  }

  static std::vector<Record> read_all(RecordingReader& reader) {
    std::vector<Record> out;
    Record r;
    while (reader.next(r)) out.push_back(r);
    return out;
  }

  static std::vector<std::uint8_t> bytes(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  static void put_bytes(const std::string& file, const std::vector<std::uint8_t>& b) {
    std::ofstream(file, std::ios::binary)
        .write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  }

  std::filesystem::path dir_;
  RecordingHeader header_;
};

void expect_equal(const std::vector<Record>& a, const std::vector<Record>& b, std::size_t n) {
  ASSERT_GE(a.size(), n);
  ASSERT_GE(b.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(a[i].topic, b[i].topic) << i;
    EXPECT_EQ(a[i].receive_ns, b[i].receive_ns) << i;
    EXPECT_EQ(a[i].source_ns, b[i].source_ns) << i;
    EXPECT_EQ(a[i].payload, b[i].payload) << i;
  }
}

// The standard CRC-32 check value (IEEE 802.3 / zlib): crc32("123456789") = 0xCBF43926.
TEST(Crc32, CheckValue) {
  const std::string s = "123456789";
  EXPECT_EQ(crc32(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(s.data()),
                                                s.size())),
            0xCBF43926u);
  // Continued over two halves = over the whole.
  const auto* p = reinterpret_cast<const std::uint8_t*>(s.data());
  EXPECT_EQ(
      crc32(std::span<const std::uint8_t>(p + 4, 5), crc32(std::span<const std::uint8_t>(p, 4))),
      0xCBF43926u);
}

TEST_F(RecordingFormat, RecordsRoundTripBitForBit) {
  const auto records = sample_records();
  write(path("a.helixrec"), records);
  RecordingReader reader(path("a.helixrec"));
  ASSERT_TRUE(reader.ok()) << reader.reason;
  EXPECT_EQ(reader.header().start_ns, header_.start_ns);
  EXPECT_EQ(reader.header().domain_id, 42u);
  ASSERT_EQ(reader.header().topics.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(reader.header().topics[i].name, header_.topics[i].name);
    EXPECT_EQ(reader.header().topics[i].type, header_.topics[i].type);
    EXPECT_EQ(reader.header().topics[i].schema_version, 3u);
  }
  const auto back = read_all(reader);
  ASSERT_EQ(back.size(), records.size());
  expect_equal(back, records, records.size());
  EXPECT_TRUE(reader.warning.empty()) << reader.warning;
}

// The bytes of docs/recording.md, assembled here by hand: magic, little-endian fields, a record
// {topic, receive, source, size, payload, CRC-32 of the preceding record bytes}.
TEST_F(RecordingFormat, BytesAreTheDocumentedLayout) {
  header_.topics = {{"ab", "T", 7}};
  RecordingWriter w(path("b.helixrec"), header_);
  const std::vector<std::uint8_t> payload = {0x00, 0x01, 0xAA};
  ASSERT_TRUE(w.append(0, 0x0102030405060708, -2, payload));
  ASSERT_TRUE(w.close());
  std::vector<std::uint8_t> expected = {'H', 'E', 'L', 'I', 'X', 'R', 'E', 'C', 1, 0, 0, 0};
  auto le = [&expected](std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) expected.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  };
  le(static_cast<std::uint64_t>(header_.start_ns), 8);
  le(42, 4);
  le(1, 4);
  le(2, 2);
  expected.push_back('a');
  expected.push_back('b');
  le(1, 2);
  expected.push_back('T');
  le(7, 4);
  const std::size_t record_start = expected.size();
  le(0, 4);
  le(0x0102030405060708, 8);
  le(static_cast<std::uint64_t>(-2), 8);
  le(3, 4);
  expected.insert(expected.end(), payload.begin(), payload.end());
  const std::uint32_t crc = crc32(std::span<const std::uint8_t>(expected.data() + record_start,
                                                                expected.size() - record_start));
  le(crc, 4);
  EXPECT_EQ(bytes(path("b.helixrec")), expected);
}

// A kill cuts the last record anywhere: every cut loses that record only, with a warning.
TEST_F(RecordingFormat, TruncatedLastRecordIsIgnoredWithAWarning) {
  auto records = sample_records();
  records.resize(4);  // the last one is 51 bytes of payload
  write(path("full.helixrec"), records);
  const auto full = bytes(path("full.helixrec"));
  const std::size_t last = 24 + records.back().payload.size() + 4;
  for (std::size_t cut = 1; cut < last; ++cut) {
    std::vector<std::uint8_t> b(full.begin(), full.end() - static_cast<std::ptrdiff_t>(cut));
    put_bytes(path("cut.helixrec"), b);
    RecordingReader reader(path("cut.helixrec"));
    ASSERT_TRUE(reader.ok()) << reader.reason;
    const auto back = read_all(reader);
    ASSERT_EQ(back.size(), 3u) << "cut " << cut;
    expect_equal(back, records, 3);
    const std::string tail = "the last " + std::to_string(last - cut) + " bytes are ignored";
    EXPECT_NE(reader.warning.find("truncated record at byte " + std::to_string(full.size() - last)),
              std::string::npos)
        << reader.warning;
    EXPECT_NE(reader.warning.find(tail), std::string::npos) << reader.warning;
    EXPECT_NE(reader.warning.find("cut.helixrec"), std::string::npos) << reader.warning;
  }
}

// A tail the file system never wrote (zeros after a crash) or a flipped byte fails the CRC.
TEST_F(RecordingFormat, CorruptTailFailsTheChecksum) {
  const auto records = sample_records();
  write(path("full.helixrec"), records);
  auto zeros = bytes(path("full.helixrec"));
  const std::size_t end = zeros.size();
  zeros.resize(end + 4096, 0);
  put_bytes(path("zeros.helixrec"), zeros);
  RecordingReader reader(path("zeros.helixrec"));
  const auto back = read_all(reader);
  ASSERT_EQ(back.size(), records.size());
  expect_equal(back, records, records.size());
  EXPECT_NE(reader.warning.find("at byte " + std::to_string(end) + ": the last 4096 bytes"),
            std::string::npos)
      << reader.warning;

  auto flipped = bytes(path("full.helixrec"));
  flipped[flipped.size() - 10] ^= 0x01;  // in the last record's payload
  put_bytes(path("flipped.helixrec"), flipped);
  RecordingReader r2(path("flipped.helixrec"));
  EXPECT_EQ(read_all(r2).size(), records.size() - 1);
  EXPECT_NE(r2.warning.find("CRC mismatch"), std::string::npos) << r2.warning;
}

TEST_F(RecordingFormat, BadHeadersAreRefusedNamingTheFile) {
  write(path("good.helixrec"), sample_records());
  const auto good = bytes(path("good.helixrec"));
  struct Case {
    std::string name;
    std::vector<std::uint8_t> bytes;
    std::string reason;
  };
  std::vector<std::uint8_t> magic = good, version = good;
  magic[0] = 'h';
  version[8] = 2;
  const std::vector<Case> cases = {
      {"magic.helixrec", magic, "not a helix recording"},
      {"version.helixrec", version, "recording format version 2, this helix reads version 1"},
      {"empty.helixrec", {}, "not a helix recording"},
      {"short.helixrec", std::vector<std::uint8_t>(good.begin(), good.begin() + 20),
       "header cut short"},
      {"topics.helixrec", std::vector<std::uint8_t>(good.begin(), good.begin() + 40),
       "header cut short in topic 0 of 3"},
  };
  for (const Case& c : cases) {
    put_bytes(path(c.name), c.bytes);
    RecordingReader reader(path(c.name));
    EXPECT_FALSE(reader.ok()) << c.name;
    EXPECT_NE(reader.reason.find(path(c.name) + ": " + c.reason), std::string::npos)
        << reader.reason;
    Record r;
    EXPECT_FALSE(reader.next(r));
  }
  RecordingReader missing(path("missing.helixrec"));
  EXPECT_FALSE(missing.ok());
  EXPECT_NE(missing.reason.find("missing.helixrec: cannot open"), std::string::npos)
      << missing.reason;
}

TEST_F(RecordingFormat, WriterRefusesAnUnknownTopicAndAnUnwritablePath) {
  RecordingWriter w(path("w.helixrec"), header_);
  EXPECT_FALSE(w.append(3, 0, 0, {}));
  EXPECT_NE(w.reason.find("topic index 3, the file has 3 topics"), std::string::npos) << w.reason;
  RecordingWriter nowhere(path("no/such/dir/w.helixrec"), header_);
  EXPECT_FALSE(nowhere.ok());
  EXPECT_NE(nowhere.reason.find("no/such/dir/w.helixrec: cannot open for writing"),
            std::string::npos)
      << nowhere.reason;
}

// A recording is a flight's data: a second writer on its path is refused and the first file
// reads back whole; asked to replace, it does.
TEST_F(RecordingFormat, AnExistingRecordingIsNotOverwrittenUnlessAsked) {
  const std::string file = path("kept.helixrec");
  const std::vector<std::uint8_t> payload{0, 1, 0, 0, 42};
  {
    RecordingWriter w(file, header_);
    ASSERT_TRUE(w.ok()) << w.reason;
    ASSERT_TRUE(w.append(0, 10, 20, payload));
    ASSERT_TRUE(w.close());
  }
  const auto size = std::filesystem::file_size(file);
  {
    RecordingWriter again(file, header_);
    EXPECT_FALSE(again.ok());
    EXPECT_NE(again.reason.find("kept.helixrec: already exists, not overwritten"),
              std::string::npos)
        << again.reason;
  }
  EXPECT_EQ(std::filesystem::file_size(file), size);
  {
    RecordingReader kept(file);
    ASSERT_TRUE(kept.ok()) << kept.reason;
    Record r;
    ASSERT_TRUE(kept.next(r)) << kept.reason;
    EXPECT_EQ(r.receive_ns, 10);
  }
  {
    RecordingWriter replaced(file, header_, true);
    EXPECT_TRUE(replaced.ok()) << replaced.reason;
  }
  EXPECT_LT(std::filesystem::file_size(file), size);
}

}  // namespace
}  // namespace helix::record
