// harmonav::mcap: a writer of MCAP files (https://mcap.dev/spec, major version 0), the
// log container that Foxglove, the mcap tools and ROS 2 (rosbag2's mcap storage) read.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace harmonav::mcap {

struct WriterParams {
  std::string profile{"ros2"};       //!< Header.profile ("ros2": CDR messages with ros2msg schemas)
  std::size_t chunk_size{1u << 20};  //!< a chunk is closed when its records reach this size [bytes]
  double flush_interval{1.0};        //!< ... or when it spans this much log time [s] (0: size only)
  void validate() const;             //!< throws ConfigError
};

//! Writes one MCAP file: magic, Header, then Schema and Channel records and
//! uncompressed Chunks of Messages, each chunk followed by its Message Index
//! records; on close() the Data End record, a Summary section (schemas, channels,
//! Statistics, Chunk Indexes), the Summary Offset section and the Footer. CRC-32s
//! are written for every chunk, the data section and the summary.
//!
//! Messages are buffered in the open chunk, which is written out and flushed to the
//! file when it reaches `chunk_size` or spans `flush_interval` of log time, so that a
//! crash loses at most the open chunk (the file up to there reads from the start, without
//! a summary); the file is complete (readable with its index) after close().
//! Not thread-safe: one writer per thread, or a lock around it.
class Writer {
 public:
  //! Opens (truncates) `path`; throws ConfigError naming the path when it cannot.
  explicit Writer(const std::string& path, WriterParams params = {});
  ~Writer();  //!< close(), errors swallowed
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  //! A schema: name (e.g. "sensor_msgs/msg/Image"), encoding ("ros2msg"), its text. Returns its id (>= 1).
  std::uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  //! A channel on `topic` with the given schema id and message encoding ("cdr"). Returns its id.
  std::uint16_t add_channel(const std::string& topic, std::uint16_t schema_id, const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata = {});
  //! A message; times in nanoseconds (publish_time defaults to log_time). Throws on an unknown channel.
  void write(std::uint16_t channel_id, std::uint64_t log_time, const std::vector<std::uint8_t>& data,
             std::uint64_t publish_time = UINT64_MAX);
  //! Writes the open chunk out and flushes the file.
  void flush();
  //! Finishes the file (summary and footer) and closes it. Idempotent; throws ConfigError on an I/O error.
  void close();

  bool is_open() const noexcept { return file_ != nullptr; }
  std::uint64_t message_count() const noexcept { return message_count_; }
  const std::string& path() const noexcept { return path_; }

 private:
  struct Schema {
    std::uint16_t id;
    std::string name, encoding, data;
  };
  struct Channel {
    std::uint16_t id, schema_id;
    std::string topic, encoding;
    std::map<std::string, std::string> metadata;
  };
  struct ChunkIndex {
    std::uint64_t start_time, end_time, offset, length, index_length, size;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
  };

  void put(const std::vector<std::uint8_t>& bytes);  // to the file, with the data CRC
  void write_chunk();
  void check_open() const;

  std::string path_;
  WriterParams params_;
  std::FILE* file_{nullptr};
  std::uint64_t offset_{0};
  std::uint32_t data_crc_{0};
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::vector<ChunkIndex> chunk_indexes_;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::uint64_t message_count_{0}, start_time_{UINT64_MAX}, end_time_{0};
  std::map<std::uint16_t, std::uint32_t> sequence_;
  // the open chunk
  std::vector<std::uint8_t> chunk_;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::uint64_t chunk_start_{UINT64_MAX}, chunk_end_{0};
};

//! CRC-32 (IEEE 802.3, as zlib's crc32) of `size` bytes, continuing from `crc`.
std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0) noexcept;

}  // namespace harmonav::mcap
