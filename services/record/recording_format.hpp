// The helix recording file (docs/recording.md): every sample of a run as the CDR bytes the
// middleware carried, with its receive and source times. Pure bytes in and out, no DDS: the
// recorder (recorder.hpp) writes it, `helix record info | export` read it.
//
// Layout, little-endian: "HELIXREC", u32 format version, i64 start time (ns UTC), u32 domain id,
// u32 topic count, per topic {u16 length + name, u16 length + type name, u32 schema version},
// then records {u32 topic index, i64 receive time ns, i64 source time ns, u32 payload size,
// payload, u32 CRC-32 of the record's preceding bytes}. A record cut short by a kill, or whose
// CRC does not match (a tail the file system never wrote), ends the readable part: the reader
// stops there and says so in `warning`.
#pragma once

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

namespace helix::record {

inline constexpr char kMagic[8] = {'H', 'E', 'L', 'I', 'X', 'R', 'E', 'C'};
inline constexpr std::uint32_t kFormatVersion = 1;

struct RecordingTopic {
  std::string name;                  // e.g. "helix/vehicle_state"
  std::string type;                  // registered type name, e.g. "helix::VehicleState"
  std::uint32_t schema_version = 0;  // the contract's SCHEMA_VERSION the recorder was built with
};

struct RecordingHeader {
  std::int64_t start_ns = 0;  // UTC wall clock when the recording started
  std::uint32_t domain_id = 0;
  std::vector<RecordingTopic> topics;  // a record's topic index points here
};

struct Record {
  std::uint32_t topic = 0;            // index into RecordingHeader::topics
  std::int64_t receive_ns = 0;        // UTC wall clock when the recorder took the sample
  std::int64_t source_ns = 0;         // the writer's source timestamp (UTC wall clock)
  std::vector<std::uint8_t> payload;  // CDR: 4-byte encapsulation header, then the sample
};

// CRC-32 (IEEE 802.3, the zlib one) of `bytes`, continuing from `crc`.
std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0);

// Appends records to a new file: an existing one is refused (a recording is a flight's data),
// unless `replace`. Buffered: flush() pushes what was appended to the operating system; close()
// (or the destructor) flushes and closes.
class RecordingWriter {
 public:
  RecordingWriter(const std::string& path, const RecordingHeader& header, bool replace = false);
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  bool ok() const { return reason.empty(); }
  // False (and `reason` set) when the topic index is unknown or the write failed.
  bool append(std::uint32_t topic, std::int64_t receive_ns, std::int64_t source_ns,
              std::span<const std::uint8_t> payload);
  bool flush();
  bool close();
  std::uint64_t bytes_written() const { return bytes_; }

  std::string reason;  // why the file cannot be written, naming it; empty while all is well

 private:
  bool fail(const std::string& what);

  std::string path_;
  std::FILE* file_ = nullptr;
  std::size_t topic_count_ = 0;
  std::uint64_t bytes_ = 0;
  std::vector<std::uint8_t> buffer_;
};

// Reads a recording record by record. After construction check ok(): a missing file, another
// magic, another format version or a cut header are refused with a reason naming the file.
class RecordingReader {
 public:
  explicit RecordingReader(const std::string& path);
  ~RecordingReader();
  RecordingReader(const RecordingReader&) = delete;
  RecordingReader& operator=(const RecordingReader&) = delete;

  bool ok() const { return reason.empty(); }
  const RecordingHeader& header() const { return header_; }
  // The next record; false at the end of the file, or at a truncated or corrupt tail (then
  // `warning` says at which byte and how many bytes were ignored).
  bool next(Record& record);

  std::string reason;   // why the file cannot be read; empty when the header was read
  std::string warning;  // set when the readable part ended before the end of the file

 private:
  bool read_exact(void* data, std::size_t size);
  bool stop(const std::string& what);

  std::string path_;
  std::FILE* file_ = nullptr;
  std::uint64_t size_ = 0, offset_ = 0;
  RecordingHeader header_;
};

}  // namespace helix::record
