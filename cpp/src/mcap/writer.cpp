#include "harmonav/mcap/writer.hpp"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "harmonav/error.hpp"

namespace harmonav::mcap {
namespace {

// Record opcodes of the specification.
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
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

constexpr std::array<std::uint8_t, 8> kMagic{0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

//! Little-endian serialisation of record fields.
struct Bytes {
  std::vector<std::uint8_t> b;
  template <class T>
  void le(T v) {
    for (std::size_t i = 0; i < sizeof(T); ++i) b.push_back(static_cast<std::uint8_t>((v >> (8 * i)) & 0xFF));
  }
  void u8(std::uint8_t v) { b.push_back(v); }
  void u16(std::uint16_t v) { le(v); }
  void u32(std::uint32_t v) { le(v); }
  void u64(std::uint64_t v) { le(v); }
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    b.insert(b.end(), s.begin(), s.end());
  }
  void raw(const std::vector<std::uint8_t>& v) { b.insert(b.end(), v.begin(), v.end()); }
  void string_map(const std::map<std::string, std::string>& m) {
    Bytes inner;
    for (const auto& [k, v] : m) {
      inner.str(k);
      inner.str(v);
    }
    u32(static_cast<std::uint32_t>(inner.b.size()));
    raw(inner.b);
  }
  template <class K, class V>
  void int_map(const std::map<K, V>& m) {
    u32(static_cast<std::uint32_t>(m.size() * (sizeof(K) + sizeof(V))));
    for (const auto& [k, v] : m) {
      le(k);
      le(v);
    }
  }
};

//! opcode, content length, content.
std::vector<std::uint8_t> record(Op op, const Bytes& content) {
  Bytes r;
  r.u8(op);
  r.u64(content.b.size());
  r.raw(content.b);
  return r.b;
}

Bytes schema_content(std::uint16_t id, const std::string& name, const std::string& encoding, const std::string& data) {
  Bytes c;
  c.u16(id);
  c.str(name);
  c.str(encoding);
  c.str(data);  // uint32 length-prefixed bytes
  return c;
}

Bytes channel_content(std::uint16_t id, std::uint16_t schema, const std::string& topic, const std::string& encoding,
                      const std::map<std::string, std::string>& metadata) {
  Bytes c;
  c.u16(id);
  c.u16(schema);
  c.str(topic);
  c.str(encoding);
  c.string_map(metadata);
  return c;
}

const std::array<std::uint32_t, 256>& crc_table() {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  return table;
}

}  // namespace

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc) noexcept {
  const auto& t = crc_table();
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) crc = t[(crc ^ data[i]) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

void WriterParams::validate() const {
  require(profile.find('\0') == std::string::npos, "profile", "must not hold a NUL byte");
  require(chunk_size >= 1024, "chunk_size", "must be >= 1024 bytes, got " + std::to_string(chunk_size));
  require_non_negative(flush_interval, "flush_interval");
}

Writer::Writer(const std::string& path, WriterParams params) : path_(path), params_(std::move(params)) {
  params_.validate();
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw ConfigError("path", "cannot write '" + path + "': " + std::strerror(errno));
  put(std::vector<std::uint8_t>(kMagic.begin(), kMagic.end()));
  Bytes header;
  header.str(params_.profile);
  header.str(std::string("harmonav ") + HARMONAV_VERSION);
  put(record(kHeader, header));
}

Writer::~Writer() {
  try {
    close();
  } catch (...) {
    // a destructor does not throw; close() explicitly to see I/O errors
  }
}

void Writer::check_open() const {
  if (!file_) throw ConfigError("path", "'" + path_ + "' is closed");
}

void Writer::put(const std::vector<std::uint8_t>& bytes) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size())
    throw ConfigError("path", "cannot write '" + path_ + "': " + std::strerror(errno));
  data_crc_ = crc32(bytes.data(), bytes.size(), data_crc_);
  offset_ += bytes.size();
}

std::uint16_t Writer::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  check_open();
  require(!name.empty(), "name", "a schema needs a name");
  require(schemas_.size() < 65535, "schemas", "at most 65535");
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);  // 0 is reserved ("no schema")
  schemas_.push_back({id, name, encoding, data});
  put(record(kSchema, schema_content(id, name, encoding, data)));
  return id;
}

std::uint16_t Writer::add_channel(const std::string& topic, std::uint16_t schema_id, const std::string& encoding,
                                  const std::map<std::string, std::string>& metadata) {
  check_open();
  require(!topic.empty(), "topic", "a channel needs a topic");
  require(schema_id <= schemas_.size(), "schema_id", "no schema " + std::to_string(schema_id));
  require(channels_.size() < 65535, "channels", "at most 65535");
  const auto id = static_cast<std::uint16_t>(channels_.size());
  channels_.push_back({id, schema_id, topic, encoding, metadata});
  put(record(kChannel, channel_content(id, schema_id, topic, encoding, metadata)));
  return id;
}

void Writer::write(std::uint16_t channel_id, std::uint64_t log_time, const std::vector<std::uint8_t>& data,
                   std::uint64_t publish_time) {
  check_open();
  require(channel_id < channels_.size(), "channel_id", "no channel " + std::to_string(channel_id));
  Bytes m;
  m.u16(channel_id);
  m.u32(sequence_[channel_id]++);
  m.u64(log_time);
  m.u64(publish_time == UINT64_MAX ? log_time : publish_time);
  m.raw(data);
  chunk_index_[channel_id].emplace_back(log_time, chunk_.size());
  const auto rec = record(kMessage, m);
  chunk_.insert(chunk_.end(), rec.begin(), rec.end());
  chunk_start_ = std::min(chunk_start_, log_time);
  chunk_end_ = std::max(chunk_end_, log_time);
  start_time_ = std::min(start_time_, log_time);
  end_time_ = std::max(end_time_, log_time);
  ++channel_counts_[channel_id];
  ++message_count_;
  const bool too_long =
      params_.flush_interval > 0 && static_cast<double>(chunk_end_ - chunk_start_) >= params_.flush_interval * 1e9;
  if (chunk_.size() >= params_.chunk_size || too_long) flush();  // on the disk: a crash keeps it
}

void Writer::write_chunk() {
  if (chunk_.empty()) return;
  ChunkIndex index{};
  index.start_time = chunk_start_;
  index.end_time = chunk_end_;
  index.offset = offset_;
  index.size = chunk_.size();
  Bytes c;
  c.u64(chunk_start_);
  c.u64(chunk_end_);
  c.u64(chunk_.size());                        // uncompressed size
  c.u32(crc32(chunk_.data(), chunk_.size()));  // uncompressed CRC
  c.str("");                                   // no compression
  c.u64(chunk_.size());                        // records: uint64 length-prefixed
  c.raw(chunk_);
  put(record(kChunk, c));
  index.length = offset_ - index.offset;
  const std::uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    index.index_offsets[channel] = offset_;
    Bytes mi;
    mi.u16(channel);
    mi.u32(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [time, where] : entries) {
      mi.u64(time);
      mi.u64(where);
    }
    put(record(kMessageIndex, mi));
  }
  index.index_length = offset_ - indexes_start;
  chunk_indexes_.push_back(index);
  chunk_.clear();
  chunk_index_.clear();
  chunk_start_ = UINT64_MAX;
  chunk_end_ = 0;
}

void Writer::flush() {
  check_open();
  write_chunk();
  if (std::fflush(file_) != 0) throw ConfigError("path", "cannot write '" + path_ + "': " + std::strerror(errno));
}

void Writer::close() {
  if (!file_) return;
  write_chunk();
  Bytes end;
  end.u32(data_crc_);
  put(record(kDataEnd, end));

  // Summary: schemas, channels, statistics, chunk indexes; each group's offset recorded.
  const std::uint64_t summary_start = offset_;
  std::uint32_t summary_crc = 0;
  std::vector<std::uint8_t> summary;
  struct Group {
    Op op;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group = [&](Op op, const std::vector<std::vector<std::uint8_t>>& records) {
    if (records.empty()) return;
    const std::uint64_t start = summary_start + summary.size();
    for (const auto& r : records) summary.insert(summary.end(), r.begin(), r.end());
    groups.push_back({op, start, summary_start + summary.size() - start});
  };
  std::vector<std::vector<std::uint8_t>> recs;
  for (const auto& s : schemas_) recs.push_back(record(kSchema, schema_content(s.id, s.name, s.encoding, s.data)));
  group(kSchema, recs);
  recs.clear();
  for (const auto& ch : channels_)
    recs.push_back(record(kChannel, channel_content(ch.id, ch.schema_id, ch.topic, ch.encoding, ch.metadata)));
  group(kChannel, recs);
  Bytes st;
  st.u64(message_count_);
  st.u16(static_cast<std::uint16_t>(schemas_.size()));
  st.u32(static_cast<std::uint32_t>(channels_.size()));
  st.u32(0);  // attachments
  st.u32(0);  // metadata
  st.u32(static_cast<std::uint32_t>(chunk_indexes_.size()));
  st.u64(message_count_ ? start_time_ : 0);
  st.u64(message_count_ ? end_time_ : 0);
  st.int_map(channel_counts_);
  group(kStatistics, {record(kStatistics, st)});
  recs.clear();
  for (const auto& ci : chunk_indexes_) {
    Bytes c;
    c.u64(ci.start_time);
    c.u64(ci.end_time);
    c.u64(ci.offset);
    c.u64(ci.length);
    c.int_map(ci.index_offsets);
    c.u64(ci.index_length);
    c.str("");
    c.u64(ci.size);  // compressed size
    c.u64(ci.size);  // uncompressed size
    recs.push_back(record(kChunkIndex, c));
  }
  group(kChunkIndex, recs);
  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const auto& g : groups) {
    Bytes so;
    so.u8(g.op);
    so.u64(g.start);
    so.u64(g.length);
    const auto r = record(kSummaryOffset, so);
    summary.insert(summary.end(), r.begin(), r.end());
  }
  // Footer: its CRC covers the summary up to and including summary_offset_start.
  Bytes footer_head;
  footer_head.u8(kFooter);
  footer_head.u64(8 + 8 + 4);
  footer_head.u64(summary_start);
  footer_head.u64(summary_offset_start);
  summary_crc = crc32(summary.data(), summary.size());
  summary_crc = crc32(footer_head.b.data(), footer_head.b.size(), summary_crc);
  summary.insert(summary.end(), footer_head.b.begin(), footer_head.b.end());
  Bytes crc;
  crc.u32(summary_crc);
  summary.insert(summary.end(), crc.b.begin(), crc.b.end());
  summary.insert(summary.end(), kMagic.begin(), kMagic.end());
  put(summary);
  std::FILE* f = file_;
  file_ = nullptr;
  const bool ok = std::fflush(f) == 0;
  if (std::fclose(f) != 0 || !ok) throw ConfigError("path", "cannot write '" + path_ + "': " + std::strerror(errno));
}

}  // namespace harmonav::mcap
