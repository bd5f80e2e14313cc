#pragma once
// The MCAP container's binary vocabulary (https://mcap.dev/spec, version 0): opcodes, the
// little-endian primitives, and the records this project writes and reads. Pure: bytes in,
// bytes out. Every record is opcode (1 byte), content length (uint64) and content.

#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace intent::recording {

using Bytes = std::vector<std::uint8_t>;

// "\x89MCAP0\r\n": at the start of the file and again at its very end.
inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum class Op : std::uint8_t {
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

struct McapFormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Schema {
  std::uint16_t id = 0;  // 0 is reserved ("no schema")
  std::string name, encoding;
  Bytes data;
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic, message_encoding;
  std::map<std::string, std::string> metadata;
};

struct Message {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0, publish_time_ns = 0;
  Bytes data;
};

struct ChunkIndex {
  std::uint64_t message_start_time = 0, message_end_time = 0;
  std::uint64_t chunk_start_offset = 0, chunk_length = 0;
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;  // channel -> file offset
  std::uint64_t message_index_length = 0;
  std::string compression;
  std::uint64_t compressed_size = 0, uncompressed_size = 0;
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0, attachment_count = 0, metadata_count = 0, chunk_count = 0;
  std::uint64_t message_start_time = 0, message_end_time = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

// Appends little-endian primitives and MCAP's length-prefixed strings, byte arrays and maps.
class RecordBuilder {
 public:
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void str(std::string_view s);                   // uint32 length + bytes
  void bytes32(std::span<const std::uint8_t> b);  // uint32 length + bytes
  void raw(std::span<const std::uint8_t> b) { out_.insert(out_.end(), b.begin(), b.end()); }
  Bytes& buffer() { return out_; }

 private:
  void le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  Bytes out_;
};

// Each appends one complete record (opcode, length, content) to out.
void appendHeader(Bytes& out, std::string_view profile, std::string_view library);
void appendSchema(Bytes& out, const Schema& s);
void appendChannel(Bytes& out, const Channel& c);
void appendMessage(Bytes& out, const Message& m);
void appendChunk(Bytes& out, std::uint64_t start, std::uint64_t end, std::uint64_t uncompressed_size,
                 std::uint32_t uncompressed_crc, std::string_view compression, std::span<const std::uint8_t> records);
void appendMessageIndex(Bytes& out, std::uint16_t channel,
                        const std::vector<std::pair<std::uint64_t, std::uint64_t>>& entries);
void appendChunkIndex(Bytes& out, const ChunkIndex& c);
void appendStatistics(Bytes& out, const Statistics& s);
void appendSummaryOffset(Bytes& out, Op group, std::uint64_t start, std::uint64_t length);
void appendDataEnd(Bytes& out, std::uint32_t data_crc);

// Reads primitives from a byte span; throws McapFormatError when a field runs past the end.
class RecordParser {
 public:
  explicit RecordParser(std::span<const std::uint8_t> in) : in_(in) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(le(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }
  std::string str();
  Bytes bytes32();
  std::span<const std::uint8_t> take(std::uint64_t n);
  std::span<const std::uint8_t> rest() { return take(remaining()); }
  std::size_t remaining() const { return in_.size() - pos_; }
  std::size_t position() const { return pos_; }

 private:
  std::uint64_t le(int n);
  std::span<const std::uint8_t> in_;
  std::size_t pos_ = 0;
};

Schema parseSchema(std::span<const std::uint8_t> content);
Channel parseChannel(std::span<const std::uint8_t> content);
Message parseMessage(std::span<const std::uint8_t> content);
ChunkIndex parseChunkIndex(std::span<const std::uint8_t> content);
Statistics parseStatistics(std::span<const std::uint8_t> content);

}  // namespace intent::recording
