// The recording as MCAP (docs/recording.md): records come back bit for bit, the file is the
// documented sequence of MCAP records (walked here by a parser of the spec's framing, and by
// @mcap/core in tests/node), a file cut anywhere in its last chunk (a kill) or ending in bytes the
// file system never wrote loses that chunk only, with a warning naming the byte; a file that is
// not MCAP is refused naming the file.
#include <gtest/gtest.h>
#include <sys/stat.h>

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
    header_.topics = {{"helix/vehicle_state", "helix::VehicleState", 3, "struct VehicleState {};"},
                      {"helix/imu", "helix::ImuSample", 3, "struct ImuSample {};"},
                      {"helix/planned_trajectory", "helix::PlannedTrajectory", 3, ""}};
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

  // `flush_after`: a flush (a chunk) after that many records, and at the end.
  void write(const std::string& file, const std::vector<Record>& records,
             std::size_t flush_after = 0) const {
    RecordingWriter w(file, header_);
    ASSERT_TRUE(w.ok()) << w.reason;
    for (std::size_t i = 0; i < records.size(); ++i) {
      const Record& r = records[i];
      ASSERT_TRUE(w.append(r.topic, r.receive_ns, r.source_ns, r.payload)) << w.reason;
      if (i + 1 == flush_after) {
        ASSERT_TRUE(w.flush()) << w.reason;
      }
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

// The MCAP framing (spec: opcode u8, content length u64 little-endian, content) of a file.
struct McapRecord {
  std::uint8_t op;
  std::size_t at;      // offset of the opcode
  std::size_t length;  // of the content
};
std::uint64_t le(const std::vector<std::uint8_t>& b, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(b[at + i]) << (8 * i);
  return v;
}
std::vector<McapRecord> walk(const std::vector<std::uint8_t>& b, std::size_t from, std::size_t to) {
  std::vector<McapRecord> out;
  for (std::size_t at = from; at + 9 <= to;) {
    const std::size_t length = le(b, at + 1, 8);
    out.push_back({b[at], at, length});
    at += 9 + length;
  }
  return out;
}
const std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

// The standard CRC-32 check value (IEEE 802.3 / zlib): crc32("123456789") = 0xCBF43926.
TEST(Crc32, CheckValue) {
  const std::string s = "123456789";
  const auto* p = reinterpret_cast<const std::uint8_t*>(s.data());
  EXPECT_EQ(
      crc32(std::span<const std::uint8_t>(p + 4, 5), crc32(std::span<const std::uint8_t>(p, 4))),
      0xCBF43926u);
}

TEST_F(RecordingFormat, RecordsRoundTripBitForBit) {
  const auto records = sample_records();
  write(path("a.mcap"), records, 3);
  RecordingReader reader(path("a.mcap"));
  ASSERT_TRUE(reader.ok()) << reader.reason;
  EXPECT_EQ(reader.header().start_ns, header_.start_ns);
  EXPECT_EQ(reader.header().domain_id, 42u);
  ASSERT_EQ(reader.header().topics.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(reader.header().topics[i].name, header_.topics[i].name);
    EXPECT_EQ(reader.header().topics[i].type, header_.topics[i].type);
    EXPECT_EQ(reader.header().topics[i].schema_version, 3u);
    EXPECT_EQ(reader.header().topics[i].schema, header_.topics[i].schema);
  }
  const auto back = read_all(reader);
  ASSERT_EQ(back.size(), records.size());
  expect_equal(back, records, records.size());
  EXPECT_TRUE(reader.warning.empty()) << reader.warning;
}

// The file is the documented sequence of MCAP records, and the footer, summary offsets, chunk
// indexes and message indexes point where the spec says.
TEST_F(RecordingFormat, FileIsTheDocumentedMcapLayout) {
  const auto records = sample_records();
  write(path("b.mcap"), records, 3);
  const auto b = bytes(path("b.mcap"));
  ASSERT_GE(b.size(), 16u + 9 + 20);
  EXPECT_TRUE(std::equal(kMagic, kMagic + 8, b.begin()));
  EXPECT_TRUE(std::equal(kMagic, kMagic + 8, b.end() - 8));
  const auto all = walk(b, 8, b.size() - 8);
  std::string ops;
  for (const McapRecord& r : all) ops += "0123456789ABCDEF"[r.op];
  // Header, Metadata, 3 Schemas (one per type), 3 Channels; chunk 1 (records 0-2, topics 0, 1, 2:
  // 3 message indexes), chunk 2 (records 3-6: topics 0, 1, 2); Data End; summary: 3 Schemas,
  // 3 Channels, Statistics, Metadata Index, 2 Chunk Indexes; 5 Summary Offsets; Footer.
  EXPECT_EQ(ops, "1C33344467776777F333444BD88EEEEE2");
  const McapRecord& footer = all.back();
  ASSERT_EQ(footer.length, 20u);
  const std::size_t summary_start = le(b, footer.at + 9, 8);
  const std::size_t offsets_start = le(b, footer.at + 17, 8);
  const auto data_end = std::find_if(all.begin(), all.end(), [](auto& r) { return r.op == 0xF; });
  EXPECT_EQ(summary_start, data_end->at + 9 + data_end->length);
  EXPECT_EQ(b[summary_start], 0x03);
  EXPECT_EQ(b[offsets_start], 0x0E);
  // The CRCs: data section (file start to Data End) and summary (to the footer's CRC field).
  EXPECT_EQ(le(b, data_end->at + 9, 4),
            crc32(std::span<const std::uint8_t>(b.data(), data_end->at)));
  EXPECT_EQ(le(b, footer.at + 25, 4),
            crc32(std::span<const std::uint8_t>(b.data() + summary_start,
                                                footer.at + 25 - summary_start)));
  // Each summary offset names a group of records of its opcode.
  for (const McapRecord& r : all) {
    if (r.op != 0x0E) continue;
    const std::uint8_t group = b[r.at + 9];
    const std::size_t start = le(b, r.at + 10, 8), length = le(b, r.at + 18, 8);
    for (const McapRecord& g : walk(b, start, start + length)) EXPECT_EQ(g.op, group);
  }
  // Each chunk index points at a chunk; each message index entry at a message of its channel
  // and log time inside the chunk's records.
  for (const McapRecord& ci : all) {
    if (ci.op != 0x08) continue;
    const std::size_t chunk = le(b, ci.at + 9 + 16, 8);
    ASSERT_EQ(b[chunk], 0x06);
    EXPECT_EQ(le(b, ci.at + 9 + 24, 8), 9 + le(b, chunk + 1, 8));
    const std::size_t records_at = chunk + 9 + 8 + 8 + 8 + 4 + 4 + 8;
    const std::size_t map_bytes = le(b, ci.at + 9 + 32, 4);
    for (std::size_t e = 0; e < map_bytes; e += 10) {
      const std::size_t entry = ci.at + 9 + 36 + e;
      const auto channel = le(b, entry, 2);
      const std::size_t index = le(b, entry + 2, 8);
      ASSERT_EQ(b[index], 0x07);
      EXPECT_EQ(le(b, index + 9, 2), channel);
      const std::size_t n = le(b, index + 11, 4) / 16;
      for (std::size_t k = 0; k < n; ++k) {
        const auto log_time = le(b, index + 15 + 16 * k, 8);
        const std::size_t message = records_at + le(b, index + 23 + 16 * k, 8);
        ASSERT_EQ(b[message], 0x05);
        EXPECT_EQ(le(b, message + 9, 2), channel);
        EXPECT_EQ(le(b, message + 9 + 6, 8), log_time);
      }
    }
  }
}

// A kill leaves the chunks written so far and no summary; the cut can fall anywhere in the last
// chunk: the earlier chunks read back, with a warning naming the byte.
TEST_F(RecordingFormat, FileCutInItsLastChunkKeepsTheEarlierChunks) {
  const auto records = sample_records();
  write(path("full.mcap"), records, 3);
  const auto full = bytes(path("full.mcap"));
  const auto all = walk(full, 8, full.size() - 8);
  std::vector<McapRecord> chunks;
  for (const McapRecord& r : all) {
    if (r.op == 0x06) chunks.push_back(r);
  }
  ASSERT_EQ(chunks.size(), 2u);
  const std::size_t last = chunks[1].at;
  const auto data_end = std::find_if(all.begin(), all.end(), [](auto& r) { return r.op == 0xF; });
  for (std::size_t cut = last + 1; cut < last + 9 + chunks[1].length;
       cut += cut < last + 64 ? 1 : 97) {
    put_bytes(path("cut.mcap"), std::vector<std::uint8_t>(full.begin(), full.begin() + cut));
    RecordingReader reader(path("cut.mcap"));
    ASSERT_TRUE(reader.ok()) << reader.reason;
    const auto back = read_all(reader);
    ASSERT_EQ(back.size(), 3u) << "cut " << cut;
    expect_equal(back, records, 3);
    EXPECT_NE(reader.warning.find("cut.mcap: truncated record"), std::string::npos)
        << reader.warning;
    EXPECT_NE(reader.warning.find("at byte " + std::to_string(last) + ": the last " +
                                  std::to_string(cut - last) + " bytes are ignored"),
              std::string::npos)
        << reader.warning;
  }
  // Cut after the last chunk's message indexes, before the data end: every record.
  put_bytes(path("nosummary.mcap"),
            std::vector<std::uint8_t>(full.begin(), full.begin() + data_end->at));
  RecordingReader reader(path("nosummary.mcap"));
  const auto back = read_all(reader);
  ASSERT_EQ(back.size(), records.size());
  expect_equal(back, records, records.size());
  EXPECT_NE(reader.warning.find("without its data end and summary"), std::string::npos)
      << reader.warning;
}

// A tail the file system never wrote (zeros after a crash) is named; a flipped byte in a chunk
// fails its CRC and loses that chunk only.
TEST_F(RecordingFormat, CorruptChunksAndTailsAreNamed) {
  const auto records = sample_records();
  write(path("full.mcap"), records, 3);
  const auto full = bytes(path("full.mcap"));
  const auto all = walk(full, 8, full.size() - 8);
  const auto data_end = std::find_if(all.begin(), all.end(), [](auto& r) { return r.op == 0xF; });
  auto zeros = std::vector<std::uint8_t>(full.begin(), full.begin() + data_end->at);
  zeros.resize(data_end->at + 4096, 0);
  put_bytes(path("zeros.mcap"), zeros);
  RecordingReader reader(path("zeros.mcap"));
  const auto back = read_all(reader);
  ASSERT_EQ(back.size(), records.size());
  EXPECT_NE(reader.warning.find("corrupt record (opcode 0) at byte " +
                                std::to_string(data_end->at) + ": the last 4096 bytes"),
            std::string::npos)
      << reader.warning;

  auto flipped = full;
  std::size_t last_chunk = 0;
  for (const McapRecord& r : all) {
    if (r.op == 0x06) last_chunk = r.at;
  }
  flipped[last_chunk + 9 + 45] ^= 0x01;  // in the chunk's first message
  put_bytes(path("flipped.mcap"), flipped);
  RecordingReader r2(path("flipped.mcap"));
  EXPECT_EQ(read_all(r2).size(), 3u);
  EXPECT_NE(r2.warning.find("corrupt chunk (CRC mismatch) at byte " + std::to_string(last_chunk)),
            std::string::npos)
      << r2.warning;
}

TEST_F(RecordingFormat, FilesThatAreNotMcapAreRefusedNamingTheFile) {
  write(path("good.mcap"), sample_records());
  const auto good = bytes(path("good.mcap"));
  struct Case {
    std::string name;
    std::vector<std::uint8_t> bytes;
    std::string reason;
  };
  std::vector<std::uint8_t> magic = good, header = good;
  magic[1] = 'm';
  header[8] = 0x04;
  const std::vector<Case> cases = {
      {"magic.mcap", magic, "not an MCAP recording (no MCAP magic"},
      {"empty.mcap", {}, "not an MCAP recording (no MCAP magic"},
      {"header.mcap", header, "not an MCAP recording (no header record"},
      {"short.mcap", std::vector<std::uint8_t>(good.begin(), good.begin() + 12),
       "not an MCAP recording (no header record"},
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
  RecordingReader missing(path("missing.mcap"));
  EXPECT_FALSE(missing.ok());
  EXPECT_NE(missing.reason.find("missing.mcap: cannot open"), std::string::npos) << missing.reason;
  // Inputs that never end, or would block the open: refused before a byte is read.
  ASSERT_EQ(::mkfifo(path("fifo.mcap").c_str(), 0600), 0);
  for (const std::string& endless : {path("fifo.mcap"), std::string("/dev/zero"), dir_.string()}) {
    RecordingReader reader(endless);
    EXPECT_FALSE(reader.ok()) << endless;
    EXPECT_NE(reader.reason.find(endless + ": not a regular file"), std::string::npos)
        << reader.reason;
  }
}

// Metadata a corrupt file carries: a number too large for its field is named, not wrapped
// (and not an exception out of the reader).
TEST_F(RecordingFormat, AnOverflowingMetadataNumberIsNamed) {
  std::vector<std::uint8_t> b(kMagic, kMagic + 8);
  auto u32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  };
  auto u64 = [&](std::uint64_t v) {
    for (int i = 0; i < 8; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  };
  auto str = [&](const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    b.insert(b.end(), s.begin(), s.end());
  };
  b.push_back(0x01);  // Header: two empty strings
  u64(8);
  u32(0);
  u32(0);
  const std::size_t metadata = b.size();
  const std::string key = "start_ns", value = "99999999999999999999";  // > 2^64
  b.push_back(0x0C);
  u64(4 + 15 + 4 + 4 + key.size() + 4 + value.size());
  str("helix.recording");
  u32(static_cast<std::uint32_t>(4 + key.size() + 4 + value.size()));
  str(key);
  str(value);
  put_bytes(path("overflow.mcap"), b);
  RecordingReader reader(path("overflow.mcap"));
  ASSERT_TRUE(reader.ok()) << reader.reason;
  EXPECT_TRUE(read_all(reader).empty());
  EXPECT_NE(reader.warning.find("corrupt helix.recording metadata record at byte " +
                                std::to_string(metadata)),
            std::string::npos)
      << reader.warning;
}

TEST_F(RecordingFormat, WriterRefusesAnUnknownTopicAndAnUnwritablePath) {
  RecordingWriter w(path("w.mcap"), header_);
  EXPECT_FALSE(w.append(3, 0, 0, {}));
  EXPECT_NE(w.reason.find("topic index 3, the file has 3 topics"), std::string::npos) << w.reason;
  RecordingWriter nowhere(path("no/such/dir/w.mcap"), header_);
  EXPECT_FALSE(nowhere.ok());
  EXPECT_NE(nowhere.reason.find("no/such/dir/w.mcap: cannot open for writing"), std::string::npos)
      << nowhere.reason;
}

// A recording is a flight's data: a second writer on its path is refused and the first file
// reads back whole; asked to replace, it does.
TEST_F(RecordingFormat, AnExistingRecordingIsNotOverwrittenUnlessAsked) {
  const std::string file = path("kept.mcap");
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
    EXPECT_NE(again.reason.find("kept.mcap: already exists, not overwritten"), std::string::npos)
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
