// A helix recording (docs/recording.md) is an MCAP file (mcap.dev/spec): every sample of a run as
// the CDR bytes the middleware carried (message encoding `cdr`), one channel per topic, the IDL
// of each type as its schema (`omgidl`), the receive time as log time and the writer's source
// time as publish time. Pure bytes in and out, no DDS: the recorder (recorder.hpp) writes it,
// `helix record info | export` read it, and so does any MCAP reader (Foxglove, @mcap/core).
//
// Layout: magic, Header, Metadata "helix.recording" (start_ns, domain_id), the Schemas and
// Channels, then one uncompressed Chunk (with its Message Index records) per flush, Data End;
// the summary (Schemas, Channels, Statistics, Metadata Index, Chunk Indexes) with its Summary
// Offsets, Footer, magic. A file cut by a kill keeps every chunk written before the cut: the
// reader stops at the cut chunk and says so in `warning`, naming the byte.
#pragma once

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace helix::record {

inline constexpr std::uint8_t kMcapMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
inline constexpr const char* kMetadataName = "helix.recording";

struct RecordingTopic {
  std::string name;                  // e.g. "helix/vehicle_state"
  std::string type;                  // registered type name, e.g. "helix::VehicleState"
  std::uint32_t schema_version = 0;  // the contract's SCHEMA_VERSION the recorder was built with
  std::string schema;                // the type's IDL (idl_schema.hpp): the channel's omgidl schema
};

struct RecordingHeader {
  std::int64_t start_ns = 0;  // UTC wall clock when the recording started
  std::uint32_t domain_id = 0;
  std::vector<RecordingTopic> topics;  // a record's topic index points here
};

struct Record {
  std::uint32_t topic = 0;            // index into RecordingHeader::topics (channel id - 1)
  std::int64_t receive_ns = 0;        // UTC wall clock when the recorder took the sample (log time)
  std::int64_t source_ns = 0;         // the writer's source timestamp, UTC (publish time)
  std::vector<std::uint8_t> payload;  // CDR: 4-byte encapsulation header, then the sample
};

// CRC-32 (IEEE 802.3, the zlib one) of `bytes`, continuing from `crc`.
std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0);

// Appends records to a new file: an existing one is refused (a recording is a flight's data),
// unless `replace`. Records collect in a chunk: flush() writes the chunk (and its message
// indexes) and pushes it to the operating system, as does a chunk reaching 1 MiB; close() (or the
// destructor) writes the data end, the summary and the footer.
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
  struct ChunkIndex {
    std::uint64_t start_ns, end_ns, offset, length, index_length, records_size;
    std::vector<std::pair<std::uint16_t, std::uint64_t>> index_offsets;  // channel, file offset
  };
  bool fail(const std::string& what);
  void emit(const std::vector<std::uint8_t>& bytes);  // into the data section
  void close_chunk();
  bool write_out();

  std::string path_;
  std::FILE* file_ = nullptr;
  std::size_t topic_count_ = 0;
  std::uint64_t bytes_ = 0;                       // bytes in the file
  std::vector<std::uint8_t> out_;                 // bytes not yet in the file
  std::uint32_t data_crc_ = 0;                    // CRC-32 of the data section so far
  std::vector<std::uint8_t> schemas_, channels_;  // their records, repeated in the summary
  std::uint16_t schema_count_ = 0;
  std::uint64_t metadata_offset_ = 0, metadata_length_ = 0;
  std::vector<std::uint8_t> chunk_;  // the open chunk's records
  std::uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0;
  std::vector<std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_messages_;  // per topic
  std::vector<ChunkIndex> chunks_;
  std::vector<std::uint64_t> counts_;  // messages per topic
  std::uint64_t messages_ = 0, start_ns_ = 0, end_ns_ = 0;
};

// Reads a recording record by record, in file order, checking every chunk's CRC. After
// construction check ok(): a missing file, a file that is not MCAP, or one whose channels do not
// precede its messages (not written by helix) is refused with a reason naming the file.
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
  enum class Got { kRecord, kEnd, kStop };
  Got read_record(std::uint8_t& op, std::vector<std::uint8_t>& content, std::uint64_t& at);
  bool take(std::uint8_t op, const std::vector<std::uint8_t>& content, std::uint64_t at);
  bool from_chunk(Record& record);
  bool stop(const std::string& what, std::uint64_t at);

  std::string path_;
  std::FILE* file_ = nullptr;
  std::uint64_t size_ = 0, offset_ = 0;
  std::uint32_t data_crc_ = 0;
  bool messages_started_ = false, done_ = false;
  RecordingHeader header_;
  std::vector<std::pair<std::uint16_t, RecordingTopic>> schemas_;  // schema id: type and text
  std::vector<std::pair<std::uint16_t, std::uint32_t>> channels_;  // channel id: topic index
  std::vector<std::uint8_t> chunk_;                                // the chunk being read
  std::size_t chunk_at_ = 0;
  std::uint64_t chunk_offset_ = 0;  // file offset of its records
  Record pending_;                  // a message outside chunks, read ahead
  bool has_pending_ = false;
};

}  // namespace helix::record
