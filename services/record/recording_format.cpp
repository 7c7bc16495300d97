// The recording as MCAP (mcap.dev/spec, format version 0): the records helix writes and reads,
// little-endian, strings and byte arrays prefixed with their u32 length.
#include "recording_format.hpp"

#include <sys/stat.h>
#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <limits>
#include <type_traits>

namespace helix::record {

namespace {

enum Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

constexpr std::size_t kChunkTarget = 1u << 20;  // a chunk is written once it holds 1 MiB
constexpr std::size_t kRecordHead = 1 + 8;      // opcode, u64 content length

std::array<std::uint32_t, 256> crc_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) {
      c = (c & 1u) != 0 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    }
    table[i] = c;
  }
  return table;
}

template <class T>
void put(std::vector<std::uint8_t>& out, T value) {
  using U = std::make_unsigned_t<T>;
  const U u = static_cast<U>(value);
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    out.push_back(static_cast<std::uint8_t>(u >> (8 * i)));
  }
}

void put_string(std::vector<std::uint8_t>& out, const std::string& s) {
  put(out, static_cast<std::uint32_t>(s.size()));
  out.insert(out.end(), s.begin(), s.end());
}

void put_map(std::vector<std::uint8_t>& out,
             const std::vector<std::pair<std::string, std::string>>& map) {
  std::vector<std::uint8_t> entries;
  for (const auto& [k, v] : map) {
    put_string(entries, k);
    put_string(entries, v);
  }
  put(out, static_cast<std::uint32_t>(entries.size()));
  out.insert(out.end(), entries.begin(), entries.end());
}

// Opens a record: the opcode and a length patched by end_record.
std::size_t begin_record(std::vector<std::uint8_t>& out, Op op) {
  out.push_back(op);
  put(out, std::uint64_t{0});
  return out.size();
}
void end_record(std::vector<std::uint8_t>& out, std::size_t content) {
  const std::uint64_t length = out.size() - content;
  for (std::size_t i = 0; i < 8; ++i) {
    out[content - 8 + i] = static_cast<std::uint8_t>(length >> (8 * i));
  }
}

// Bounded reads of a record's content; any read past the end clears `ok`.
struct Cursor {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  std::size_t at = 0;
  bool ok = true;

  bool has(std::size_t n) {
    ok = ok && n <= size - at;
    return ok;
  }
  template <class T>
  T get() {
    using U = std::make_unsigned_t<T>;
    if (!has(sizeof(T))) return T{};
    U u = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      u |= static_cast<U>(static_cast<U>(data[at + i]) << (8 * i));
    }
    at += sizeof(T);
    return static_cast<T>(u);
  }
  std::string string() {
    const auto n = get<std::uint32_t>();
    if (!has(n)) return {};
    std::string s(reinterpret_cast<const char*>(data + at), n);
    at += n;
    return s;
  }
  std::vector<std::pair<std::string, std::string>> map() {
    const auto n = get<std::uint32_t>();
    std::vector<std::pair<std::string, std::string>> out;
    if (!has(n)) return out;
    const std::size_t end = at + n;
    while (ok && at < end) {
      std::string k = string();
      std::string v = string();
      out.emplace_back(std::move(k), std::move(v));
    }
    ok = ok && at == end;
    return out;
  }
};

std::string value_of(const std::vector<std::pair<std::string, std::string>>& map,
                     const std::string& key) {
  for (const auto& [k, v] : map) {
    if (k == key) return v;
  }
  return {};
}

// A decimal u64 (metadata values); `ok` cleared for anything else, an overflow included.
std::uint64_t number(const std::string& s, bool& ok) {
  std::uint64_t v = 0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || error != std::errc() || end != s.data() + s.size()) ok = false;
  return v;
}

}  // namespace

std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc) {
  static const std::array<std::uint32_t, 256> table = crc_table();
  crc = ~crc;
  for (const std::uint8_t b : bytes) {
    crc = table[(crc ^ b) & 0xFFu] ^ (crc >> 8);
  }
  return ~crc;
}

RecordingWriter::RecordingWriter(const std::string& path, const RecordingHeader& header,
                                 bool replace)
    : path_(path),
      topic_count_(header.topics.size()),
      chunk_messages_(header.topics.size()),
      counts_(header.topics.size(), 0) {
  if (header.topics.size() >= std::numeric_limits<std::uint16_t>::max()) {
    fail("more than 65534 topics");
    return;
  }
  // "x": created exclusively, so an existing recording is never truncated, not even by a race.
  file_ = std::fopen(path.c_str(), replace ? "wb" : "wbx");
  if (file_ == nullptr) {
    reason = errno == EEXIST ? path + ": already exists, not overwritten (--force replaces it)"
                             : path + ": cannot open for writing: " + std::strerror(errno);
    return;
  }
  std::vector<std::uint8_t> b(std::begin(kMcapMagic), std::end(kMcapMagic));
  std::size_t c = begin_record(b, kHeader);
  put_string(b, "");  // profile: none (the types are IDL, not ROS messages)
  put_string(b, "helix");
  end_record(b, c);
  metadata_offset_ = b.size();
  c = begin_record(b, kMetadata);
  put_string(b, kMetadataName);
  put_map(b, {{"domain_id", std::to_string(header.domain_id)},
              {"start_ns", std::to_string(header.start_ns)}});
  end_record(b, c);
  metadata_length_ = b.size() - metadata_offset_;
  // One schema per type, named by it; one channel per topic, id = topic index + 1.
  std::vector<std::string> types;
  for (std::size_t i = 0; i < header.topics.size(); ++i) {
    const RecordingTopic& t = header.topics[i];
    auto known = std::find(types.begin(), types.end(), t.type);
    if (known == types.end()) {
      types.push_back(t.type);
      known = types.end() - 1;
      schema_count_ = static_cast<std::uint16_t>(types.size());
      c = begin_record(schemas_, kSchema);
      put(schemas_, static_cast<std::uint16_t>(types.size()));
      put_string(schemas_, t.type);
      put_string(schemas_, t.schema.empty() ? "" : "omgidl");
      put_string(schemas_, t.schema);
      end_record(schemas_, c);
    }
    c = begin_record(channels_, kChannel);
    put(channels_, static_cast<std::uint16_t>(i + 1));
    put(channels_, static_cast<std::uint16_t>(known - types.begin() + 1));
    put_string(channels_, t.name);
    put_string(channels_, "cdr");
    if (t.schema_version != 0) {
      put_map(channels_, {{"schema_version", std::to_string(t.schema_version)}});
    } else {
      put_map(channels_, {});
    }
    end_record(channels_, c);
  }
  b.insert(b.end(), schemas_.begin(), schemas_.end());
  b.insert(b.end(), channels_.begin(), channels_.end());
  emit(b);
  write_out();
}

RecordingWriter::~RecordingWriter() { close(); }

bool RecordingWriter::fail(const std::string& what) {
  if (reason.empty()) {
    reason = path_ + ": " + what;
  }
  return false;
}

void RecordingWriter::emit(const std::vector<std::uint8_t>& bytes) {
  data_crc_ = crc32(bytes, data_crc_);
  out_.insert(out_.end(), bytes.begin(), bytes.end());
}

bool RecordingWriter::append(std::uint32_t topic, std::int64_t receive_ns, std::int64_t source_ns,
                             std::span<const std::uint8_t> payload) {
  if (!ok()) {
    return false;
  }
  if (file_ == nullptr) {
    return fail("record appended after close");
  }
  if (topic >= topic_count_) {
    return fail("record for topic index " + std::to_string(topic) + ", the file has " +
                std::to_string(topic_count_) + " topics");
  }
  const auto log_ns = static_cast<std::uint64_t>(receive_ns);
  const bool first = chunk_.empty();
  chunk_messages_[topic].emplace_back(log_ns, chunk_.size());
  const std::size_t c = begin_record(chunk_, kMessage);
  put(chunk_, static_cast<std::uint16_t>(topic + 1));
  put(chunk_, static_cast<std::uint32_t>(counts_[topic]));  // sequence: per channel
  put(chunk_, log_ns);
  put(chunk_, static_cast<std::uint64_t>(source_ns));
  chunk_.insert(chunk_.end(), payload.begin(), payload.end());
  end_record(chunk_, c);
  chunk_start_ns_ = first ? log_ns : std::min(chunk_start_ns_, log_ns);
  chunk_end_ns_ = first ? log_ns : std::max(chunk_end_ns_, log_ns);
  start_ns_ = messages_ == 0 ? log_ns : std::min(start_ns_, log_ns);
  end_ns_ = messages_ == 0 ? log_ns : std::max(end_ns_, log_ns);
  ++counts_[topic];
  ++messages_;
  return chunk_.size() < kChunkTarget || flush();
}

void RecordingWriter::close_chunk() {
  if (chunk_.empty()) {
    return;
  }
  std::vector<std::uint8_t> b;
  std::size_t c = begin_record(b, kChunk);
  put(b, chunk_start_ns_);
  put(b, chunk_end_ns_);
  put(b, static_cast<std::uint64_t>(chunk_.size()));
  put(b, crc32(chunk_));
  put_string(b, "");  // uncompressed
  put(b, static_cast<std::uint64_t>(chunk_.size()));
  b.insert(b.end(), chunk_.begin(), chunk_.end());
  end_record(b, c);
  ChunkIndex index{
      chunk_start_ns_, chunk_end_ns_, bytes_ + out_.size(), b.size(), 0, chunk_.size(), {}};
  for (std::size_t t = 0; t < chunk_messages_.size(); ++t) {
    if (chunk_messages_[t].empty()) continue;
    index.index_offsets.emplace_back(static_cast<std::uint16_t>(t + 1), index.offset + b.size());
    const std::size_t start = b.size();
    c = begin_record(b, kMessageIndex);
    put(b, static_cast<std::uint16_t>(t + 1));
    put(b, static_cast<std::uint32_t>(16 * chunk_messages_[t].size()));
    for (const auto& [log_ns, offset] : chunk_messages_[t]) {
      put(b, log_ns);
      put(b, offset);
    }
    end_record(b, c);
    index.index_length += b.size() - start;
    chunk_messages_[t].clear();
  }
  emit(b);
  chunks_.push_back(std::move(index));
  chunk_.clear();
}

bool RecordingWriter::write_out() {
  if (!out_.empty()) {
    if (std::fwrite(out_.data(), 1, out_.size(), file_) != out_.size()) {
      out_.clear();
      return fail(std::string("write failed: ") + std::strerror(errno));
    }
    bytes_ += out_.size();
    out_.clear();
  }
  if (std::fflush(file_) != 0) {
    return fail(std::string("flush failed: ") + std::strerror(errno));
  }
  return ok();
}

bool RecordingWriter::flush() {
  if (file_ == nullptr || !ok()) {
    return ok();
  }
  close_chunk();
  return write_out();
}

bool RecordingWriter::close() {
  if (file_ == nullptr) {
    return ok();
  }
  if (ok()) {
    close_chunk();
    std::vector<std::uint8_t> b;
    std::size_t c = begin_record(b, kDataEnd);
    put(b, data_crc_);
    end_record(b, c);
    // The summary: each group of records with its offset, for readers that seek.
    const std::uint64_t summary_start = bytes_ + out_.size() + b.size();
    std::vector<std::uint8_t> s;
    std::vector<std::uint8_t> offsets;
    auto group = [&](Op op, std::size_t from) {
      if (s.size() == from) return;
      const std::size_t o = begin_record(offsets, kSummaryOffset);
      offsets.push_back(op);
      put(offsets, summary_start + from);
      put(offsets, static_cast<std::uint64_t>(s.size() - from));
      end_record(offsets, o);
    };
    std::size_t from = s.size();
    s.insert(s.end(), schemas_.begin(), schemas_.end());
    group(kSchema, from);
    from = s.size();
    s.insert(s.end(), channels_.begin(), channels_.end());
    group(kChannel, from);
    from = s.size();
    c = begin_record(s, kStatistics);
    put(s, messages_);
    put(s, schema_count_);
    put(s, static_cast<std::uint32_t>(topic_count_));
    put(s, std::uint32_t{0});  // attachments
    put(s, std::uint32_t{1});  // metadata
    put(s, static_cast<std::uint32_t>(chunks_.size()));
    put(s, start_ns_);
    put(s, end_ns_);
    put(s, static_cast<std::uint32_t>(10 * topic_count_));
    for (std::size_t t = 0; t < topic_count_; ++t) {
      put(s, static_cast<std::uint16_t>(t + 1));
      put(s, counts_[t]);
    }
    end_record(s, c);
    group(kStatistics, from);
    from = s.size();
    c = begin_record(s, kMetadataIndex);
    put(s, metadata_offset_);
    put(s, metadata_length_);
    put_string(s, kMetadataName);
    end_record(s, c);
    group(kMetadataIndex, from);
    from = s.size();
    for (const ChunkIndex& i : chunks_) {
      c = begin_record(s, kChunkIndex);
      put(s, i.start_ns);
      put(s, i.end_ns);
      put(s, i.offset);
      put(s, i.length);
      put(s, static_cast<std::uint32_t>(10 * i.index_offsets.size()));
      for (const auto& [channel, offset] : i.index_offsets) {
        put(s, channel);
        put(s, offset);
      }
      put(s, i.index_length);
      put_string(s, "");
      put(s, i.records_size);  // compressed size = uncompressed size
      put(s, i.records_size);
      end_record(s, c);
    }
    group(kChunkIndex, from);
    s.insert(s.end(), offsets.begin(), offsets.end());
    // The footer's CRC covers the summary and the footer up to the CRC itself.
    std::vector<std::uint8_t> footer{kFooter};
    put(footer, std::uint64_t{8 + 8 + 4});
    put(footer, summary_start);
    put(footer, summary_start + s.size() - offsets.size());
    put(footer, crc32(footer, crc32(s)));
    out_.insert(out_.end(), b.begin(), b.end());
    out_.insert(out_.end(), s.begin(), s.end());
    out_.insert(out_.end(), footer.begin(), footer.end());
    out_.insert(out_.end(), std::begin(kMcapMagic), std::end(kMcapMagic));
    write_out();
  }
  if (std::fclose(file_) != 0) {
    fail(std::string("close failed: ") + std::strerror(errno));
  }
  file_ = nullptr;
  return ok();
}

RecordingReader::RecordingReader(const std::string& path) : path_(path) {
  // A FIFO would block the open until a writer came, a device would never end: only a regular
  // file is a recording.
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0 && !S_ISREG(info.st_mode)) {
    reason = path + ": not a regular file (a FIFO, device or folder is not read as a recording)";
    return;
  }
  file_ = std::fopen(path.c_str(), "rb");
  if (file_ == nullptr) {
    reason = path + ": cannot open: " + std::strerror(errno);
    return;
  }
  std::fseek(file_, 0, SEEK_END);
  size_ = static_cast<std::uint64_t>(std::ftell(file_));
  std::fseek(file_, 0, SEEK_SET);
  std::uint8_t magic[8];
  if (size_ < 8 || std::fread(magic, 1, 8, file_) != 8 || std::memcmp(magic, kMcapMagic, 8) != 0) {
    reason = path + ": not an MCAP recording (no MCAP magic at its start)";
    return;
  }
  offset_ = 8;
  data_crc_ = crc32(magic);
  // The header, then everything up to the first message: the topics are known before next().
  std::uint8_t op = 0;
  std::vector<std::uint8_t> content;
  std::uint64_t at = 0;
  if (read_record(op, content, at) != Got::kRecord || op != kHeader) {
    reason = path + ": not an MCAP recording (no header record after the magic)";
    warning.clear();
    return;
  }
  while (!messages_started_ && !done_) {
    const Got got = read_record(op, content, at);
    if (got != Got::kRecord || !take(op, content, at)) break;
  }
  if (!reason.empty()) {
    header_.topics.clear();
  }
}

RecordingReader::~RecordingReader() {
  if (file_ != nullptr) {
    std::fclose(file_);
  }
}

bool RecordingReader::stop(const std::string& what, std::uint64_t at) {
  warning = path_ + ": " + what + " at byte " + std::to_string(at) + ": the last " +
            std::to_string(size_ - at) + " bytes are ignored";
  done_ = true;
  chunk_.clear();
  return false;
}

// One record of the file: its opcode and content, `at` its offset. kEnd at the end of the file,
// kStop (with the warning) for a record cut short.
RecordingReader::Got RecordingReader::read_record(std::uint8_t& op,
                                                  std::vector<std::uint8_t>& content,
                                                  std::uint64_t& at) {
  at = offset_;
  if (done_) return Got::kEnd;
  if (offset_ == size_) {
    done_ = true;
    warning = path_ + ": ends at byte " + std::to_string(size_) +
              " without its data end and summary (the recorder was not stopped cleanly): every "
              "chunk before that was read";
    return Got::kEnd;
  }
  std::uint8_t head[kRecordHead];
  if (size_ - offset_ < kRecordHead || std::fread(head, 1, kRecordHead, file_) != kRecordHead) {
    stop("truncated record", at);
    return Got::kStop;
  }
  Cursor h{head + 1, 8};
  const auto length = h.get<std::uint64_t>();
  if (length > size_ - offset_ - kRecordHead) {
    stop("truncated record (opcode " + std::to_string(head[0]) + ", " + std::to_string(length) +
             " bytes)",
         at);
    return Got::kStop;
  }
  content.resize(length);
  if (length > 0 && std::fread(content.data(), 1, length, file_) != length) {
    stop("read failed", at);
    return Got::kStop;
  }
  op = head[0];
  offset_ += kRecordHead + length;
  if (op != kDataEnd && op != kFooter) {
    data_crc_ = crc32(content, crc32(head, data_crc_));
  }
  return Got::kRecord;
}

// Acts on one record of the data section (or of a chunk); false when reading must stop.
bool RecordingReader::take(std::uint8_t op, const std::vector<std::uint8_t>& content,
                           std::uint64_t at) {
  Cursor c{content.data(), content.size()};
  auto corrupt = [&](const char* record) {
    return stop(std::string("corrupt ") + record + " record", at);
  };
  switch (op) {
    case kSchema: {
      const auto id = c.get<std::uint16_t>();
      RecordingTopic t;
      t.type = c.string();
      const std::string encoding = c.string();
      t.schema = c.string();
      if (!c.ok) return corrupt("schema");
      schemas_.emplace_back(id, std::move(t));
      return true;
    }
    case kChannel: {
      const auto id = c.get<std::uint16_t>();
      const auto schema = c.get<std::uint16_t>();
      RecordingTopic t;
      t.name = c.string();
      const std::string encoding = c.string();
      const auto metadata = c.map();
      if (!c.ok) return corrupt("channel");
      if (messages_started_) {
        return stop("channel " + t.name + " defined after the first message (not a helix layout)",
                    at);
      }
      for (const auto& [sid, s] : schemas_) {
        if (sid == schema) {
          t.type = s.type;
          t.schema = s.schema;
        }
      }
      bool ok = true;
      const std::string version = value_of(metadata, "schema_version");
      const std::uint64_t v = version.empty() ? 0 : number(version, ok);
      if (!ok || v > std::numeric_limits<std::uint32_t>::max()) return corrupt("channel");
      t.schema_version = static_cast<std::uint32_t>(v);
      channels_.emplace_back(id, static_cast<std::uint32_t>(header_.topics.size()));
      header_.topics.push_back(std::move(t));
      return true;
    }
    case kMetadata: {
      const std::string name = c.string();
      const auto map = c.map();
      if (!c.ok) return corrupt("metadata");
      if (name == kMetadataName) {
        bool ok = true;
        const std::uint64_t start = number(value_of(map, "start_ns"), ok);
        const std::uint64_t domain = number(value_of(map, "domain_id"), ok);
        if (!ok || start > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()) ||
            domain > std::numeric_limits<std::uint32_t>::max()) {
          return corrupt("helix.recording metadata");
        }
        header_.start_ns = static_cast<std::int64_t>(start);
        header_.domain_id = static_cast<std::uint32_t>(domain);
      }
      return true;
    }
    case kMessage: {
      const auto channel = c.get<std::uint16_t>();
      c.get<std::uint32_t>();
      pending_.receive_ns = static_cast<std::int64_t>(c.get<std::uint64_t>());
      pending_.source_ns = static_cast<std::int64_t>(c.get<std::uint64_t>());
      if (!c.ok) return corrupt("message");
      const auto known = std::find_if(channels_.begin(), channels_.end(),
                                      [&](const auto& ch) { return ch.first == channel; });
      if (known == channels_.end()) {
        return stop("message on unknown channel " + std::to_string(channel), at);
      }
      pending_.topic = known->second;
      pending_.payload.assign(content.begin() + static_cast<std::ptrdiff_t>(c.at), content.end());
      messages_started_ = has_pending_ = true;
      return true;
    }
    case kChunk: {
      c.get<std::uint64_t>();
      c.get<std::uint64_t>();
      const auto uncompressed = c.get<std::uint64_t>();
      const auto crc = c.get<std::uint32_t>();
      const std::string compression = c.string();
      const auto length = c.get<std::uint64_t>();
      if (!c.ok || !c.has(length) || length != content.size() - c.at) return corrupt("chunk");
      if (!compression.empty()) {
        return stop("chunk compressed with '" + compression + "' (helix reads uncompressed chunks)",
                    at);
      }
      if (uncompressed != length) return corrupt("chunk");
      chunk_.assign(content.begin() + static_cast<std::ptrdiff_t>(c.at), content.end());
      if (crc != 0 && crc32(chunk_) != crc) {
        return stop("corrupt chunk (CRC mismatch)", at);
      }
      chunk_at_ = 0;
      chunk_offset_ = at + kRecordHead + c.at;
      messages_started_ = true;
      return true;
    }
    case kDataEnd: {
      const auto crc = c.get<std::uint32_t>();
      if (!c.ok) return corrupt("data end");
      if (crc != 0 && crc != data_crc_) {
        warning = path_ + ": the data section's CRC does not match its data end record";
      }
      done_ = true;
      return false;
    }
    case kFooter:
      done_ = true;
      return false;
    case 0x00:  // reserved: zeros the file system never wrote, or garbage
      return stop("corrupt record (opcode 0)", at);
    default:  // message indexes, attachments, ...: not needed to read the samples in order
      return true;
  }
}

// The next message of the chunk being read; false when it is used up (or corrupt).
bool RecordingReader::from_chunk(Record& record) {
  while (chunk_at_ < chunk_.size()) {
    const std::uint64_t at = chunk_offset_ + chunk_at_;
    Cursor h{chunk_.data() + chunk_at_, chunk_.size() - chunk_at_};
    const auto op = h.get<std::uint8_t>();
    const auto length = h.get<std::uint64_t>();
    if (!h.ok || length > chunk_.size() - chunk_at_ - kRecordHead) {
      return stop("corrupt record in chunk", at);
    }
    const std::vector<std::uint8_t> content(
        chunk_.begin() + static_cast<std::ptrdiff_t>(chunk_at_ + kRecordHead),
        chunk_.begin() + static_cast<std::ptrdiff_t>(chunk_at_ + kRecordHead + length));
    chunk_at_ += kRecordHead + length;
    if (op == kChunk || op == kDataEnd || op == kFooter) {
      return stop("corrupt record in chunk", at);
    }
    if (!take(op, content, at)) return false;
    if (has_pending_) {
      has_pending_ = false;
      record = std::move(pending_);
      return true;
    }
  }
  chunk_.clear();
  return false;
}

bool RecordingReader::next(Record& record) {
  if (!ok()) {
    return false;
  }
  for (;;) {
    if (has_pending_) {
      has_pending_ = false;
      record = std::move(pending_);
      return true;
    }
    if (from_chunk(record)) return true;
    std::uint8_t op = 0;
    std::vector<std::uint8_t> content;
    std::uint64_t at = 0;
    if (read_record(op, content, at) != Got::kRecord || !take(op, content, at)) {
      return from_chunk(record);
    }
  }
}

}  // namespace helix::record
