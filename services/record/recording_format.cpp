#include "recording_format.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <type_traits>

namespace helix::record {

namespace {

constexpr std::uint32_t kMaxRecordPayload = 1u << 30;  // 1 GiB: anything larger is corruption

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

template <class T>
T get(const std::uint8_t* in) {
  using U = std::make_unsigned_t<T>;
  U u = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    u |= static_cast<U>(static_cast<U>(in[i]) << (8 * i));
  }
  return static_cast<T>(u);
}

void put_string(std::vector<std::uint8_t>& out, const std::string& s) {
  put(out, static_cast<std::uint16_t>(s.size()));
  out.insert(out.end(), s.begin(), s.end());
}

constexpr std::size_t kRecordHead = 4 + 8 + 8 + 4;  // topic, receive, source, payload size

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
    : path_(path), topic_count_(header.topics.size()) {
  // "x": created exclusively, so an existing recording is never truncated, not even by a race.
  file_ = std::fopen(path.c_str(), replace ? "wb" : "wbx");
  if (file_ == nullptr) {
    reason = errno == EEXIST ? path + ": already exists, not overwritten (--force replaces it)"
                             : path + ": cannot open for writing: " + std::strerror(errno);
    return;
  }
  std::vector<std::uint8_t> head(std::begin(kMagic), std::end(kMagic));
  put(head, kFormatVersion);
  put(head, header.start_ns);
  put(head, header.domain_id);
  put(head, static_cast<std::uint32_t>(header.topics.size()));
  for (const RecordingTopic& t : header.topics) {
    if (t.name.size() > 0xFFFF || t.type.size() > 0xFFFF) {
      fail("topic name or type longer than 65535 bytes");
      return;
    }
    put_string(head, t.name);
    put_string(head, t.type);
    put(head, t.schema_version);
  }
  buffer_ = std::move(head);
  flush();
}

RecordingWriter::~RecordingWriter() { close(); }

bool RecordingWriter::fail(const std::string& what) {
  if (reason.empty()) {
    reason = path_ + ": " + what;
  }
  return false;
}

bool RecordingWriter::append(std::uint32_t topic, std::int64_t receive_ns, std::int64_t source_ns,
                             std::span<const std::uint8_t> payload) {
  if (!ok()) {
    return false;
  }
  if (topic >= topic_count_) {
    return fail("record for topic index " + std::to_string(topic) + ", the file has " +
                std::to_string(topic_count_) + " topics");
  }
  if (payload.size() > kMaxRecordPayload) {
    return fail("payload of " + std::to_string(payload.size()) + " bytes is too large");
  }
  const std::size_t start = buffer_.size();
  put(buffer_, topic);
  put(buffer_, receive_ns);
  put(buffer_, source_ns);
  put(buffer_, static_cast<std::uint32_t>(payload.size()));
  buffer_.insert(buffer_.end(), payload.begin(), payload.end());
  const std::uint32_t crc =
      crc32(std::span<const std::uint8_t>(buffer_.data() + start, buffer_.size() - start));
  put(buffer_, crc);
  return buffer_.size() < (1u << 20) || flush();
}

bool RecordingWriter::flush() {
  if (file_ == nullptr) {
    return ok();
  }
  if (!buffer_.empty()) {
    if (std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) {
      buffer_.clear();
      return fail(std::string("write failed: ") + std::strerror(errno));
    }
    bytes_ += buffer_.size();
    buffer_.clear();
  }
  if (std::fflush(file_) != 0) {
    return fail(std::string("flush failed: ") + std::strerror(errno));
  }
  return ok();
}

bool RecordingWriter::close() {
  if (file_ == nullptr) {
    return ok();
  }
  flush();
  if (std::fclose(file_) != 0) {
    fail(std::string("close failed: ") + std::strerror(errno));
  }
  file_ = nullptr;
  return ok();
}

RecordingReader::RecordingReader(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "rb");
  if (file_ == nullptr) {
    reason = path + ": cannot open: " + std::strerror(errno);
    return;
  }
  std::fseek(file_, 0, SEEK_END);
  size_ = static_cast<std::uint64_t>(std::ftell(file_));
  std::fseek(file_, 0, SEEK_SET);
  std::uint8_t fixed[8 + 4 + 8 + 4 + 4];
  if (!read_exact(fixed, 8) || std::memcmp(fixed, kMagic, 8) != 0) {
    reason = path + ": not a helix recording (no \"HELIXREC\" magic at its start)";
    return;
  }
  if (!read_exact(fixed + 8, sizeof fixed - 8)) {
    reason = path + ": header cut short (" + std::to_string(size_) + " bytes)";
    return;
  }
  const auto version = get<std::uint32_t>(fixed + 8);
  if (version != kFormatVersion) {
    reason = path + ": recording format version " + std::to_string(version) +
             ", this helix reads version " + std::to_string(kFormatVersion);
    return;
  }
  header_.start_ns = get<std::int64_t>(fixed + 12);
  header_.domain_id = get<std::uint32_t>(fixed + 20);
  const auto count = get<std::uint32_t>(fixed + 24);
  auto read_string = [this](std::string& s) {
    std::uint8_t n[2];
    if (!read_exact(n, 2)) {
      return false;
    }
    s.resize(get<std::uint16_t>(n));
    return read_exact(s.data(), s.size());
  };
  for (std::uint32_t i = 0; i < count; ++i) {
    RecordingTopic t;
    std::uint8_t v[4];
    if (!read_string(t.name) || !read_string(t.type) || !read_exact(v, 4)) {
      reason = path + ": header cut short in topic " + std::to_string(i) + " of " +
               std::to_string(count);
      header_.topics.clear();
      return;
    }
    t.schema_version = get<std::uint32_t>(v);
    header_.topics.push_back(std::move(t));
  }
}

RecordingReader::~RecordingReader() {
  if (file_ != nullptr) {
    std::fclose(file_);
  }
}

bool RecordingReader::read_exact(void* data, std::size_t size) {
  if (size == 0) {
    return true;
  }
  if (std::fread(data, 1, size, file_) != size) {
    return false;
  }
  offset_ += size;
  return true;
}

bool RecordingReader::stop(const std::string& what) {
  warning = path_ + ": " + what + " at byte " + std::to_string(offset_) + ": the last " +
            std::to_string(size_ - offset_) + " bytes are ignored";
  offset_ = size_;
  return false;
}

bool RecordingReader::next(Record& record) {
  if (!ok() || offset_ >= size_) {
    return false;
  }
  const std::uint64_t start = offset_;
  std::uint8_t head[kRecordHead];
  if (!read_exact(head, kRecordHead)) {
    offset_ = start;
    return stop("truncated record");
  }
  const auto size = get<std::uint32_t>(head + 20);
  const auto topic = get<std::uint32_t>(head);
  if (size > kMaxRecordPayload || size > size_ - offset_) {
    offset_ = start;
    return stop(size > kMaxRecordPayload ? "corrupt record (payload size)" : "truncated record");
  }
  record.payload.resize(size);
  std::uint8_t crc_bytes[4];
  if (!read_exact(record.payload.data(), size) || !read_exact(crc_bytes, 4)) {
    offset_ = start;
    return stop("truncated record");
  }
  const std::uint32_t crc = crc32(record.payload, crc32(std::span<const std::uint8_t>(head)));
  if (crc != get<std::uint32_t>(crc_bytes) || topic >= header_.topics.size()) {
    offset_ = start;
    return stop(topic >= header_.topics.size() ? "corrupt record (topic index)"
                                               : "corrupt record (CRC mismatch)");
  }
  record.topic = topic;
  record.receive_ns = get<std::int64_t>(head + 4);
  record.source_ns = get<std::int64_t>(head + 12);
  return true;
}

}  // namespace helix::record
