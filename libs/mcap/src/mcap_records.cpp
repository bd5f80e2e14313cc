#include "intent/mcap/mcap_records.h"

namespace intent::recording {

namespace {

// Writes opcode and content length around the content that fill() appends.
template <typename Fill>
void record(Bytes& out, Op op, Fill&& fill) {
  RecordBuilder b;
  fill(b);
  const Bytes& content = b.buffer();
  RecordBuilder head;
  head.u8(static_cast<std::uint8_t>(op));
  head.u64(content.size());
  out.insert(out.end(), head.buffer().begin(), head.buffer().end());
  out.insert(out.end(), content.begin(), content.end());
}

// Maps and arrays carry their length in bytes (uint32), not in entries.
template <typename Fill>
void lengthPrefixed32(RecordBuilder& b, Fill&& fill) {
  RecordBuilder inner;
  fill(inner);
  b.u32(static_cast<std::uint32_t>(inner.buffer().size()));
  b.raw(inner.buffer());
}

template <typename Value, typename ReadValue>
std::map<std::uint16_t, Value> parseMapU16(RecordParser& p, ReadValue&& read) {
  const std::uint32_t length = p.u32();
  RecordParser entries(p.take(length));
  std::map<std::uint16_t, Value> m;
  while (entries.remaining() > 0) {
    const std::uint16_t key = entries.u16();
    m[key] = read(entries);
  }
  return m;
}

}  // namespace

void RecordBuilder::str(std::string_view s) {
  u32(static_cast<std::uint32_t>(s.size()));
  out_.insert(out_.end(), s.begin(), s.end());
}

void RecordBuilder::bytes32(std::span<const std::uint8_t> b) {
  u32(static_cast<std::uint32_t>(b.size()));
  raw(b);
}

void appendHeader(Bytes& out, std::string_view profile, std::string_view library) {
  record(out, Op::kHeader, [&](RecordBuilder& b) {
    b.str(profile);
    b.str(library);
  });
}

void appendSchema(Bytes& out, const Schema& s) {
  record(out, Op::kSchema, [&](RecordBuilder& b) {
    b.u16(s.id);
    b.str(s.name);
    b.str(s.encoding);
    b.bytes32(s.data);
  });
}

void appendChannel(Bytes& out, const Channel& c) {
  record(out, Op::kChannel, [&](RecordBuilder& b) {
    b.u16(c.id);
    b.u16(c.schema_id);
    b.str(c.topic);
    b.str(c.message_encoding);
    lengthPrefixed32(b, [&](RecordBuilder& m) {
      for (const auto& [k, v] : c.metadata) {
        m.str(k);
        m.str(v);
      }
    });
  });
}

void appendMessage(Bytes& out, const Message& m) {
  record(out, Op::kMessage, [&](RecordBuilder& b) {
    b.u16(m.channel_id);
    b.u32(m.sequence);
    b.u64(m.log_time_ns);
    b.u64(m.publish_time_ns);
    b.raw(m.data);  // the rest of the record, no length of its own
  });
}

void appendChunk(Bytes& out, std::uint64_t start, std::uint64_t end, std::uint64_t uncompressed_size,
                 std::uint32_t uncompressed_crc, std::string_view compression, std::span<const std::uint8_t> records) {
  record(out, Op::kChunk, [&](RecordBuilder& b) {
    b.u64(start);
    b.u64(end);
    b.u64(uncompressed_size);
    b.u32(uncompressed_crc);
    b.str(compression);
    b.u64(records.size());  // records: uint64 length prefix
    b.raw(records);
  });
}

void appendMessageIndex(Bytes& out, std::uint16_t channel,
                        const std::vector<std::pair<std::uint64_t, std::uint64_t>>& entries) {
  record(out, Op::kMessageIndex, [&](RecordBuilder& b) {
    b.u16(channel);
    lengthPrefixed32(b, [&](RecordBuilder& a) {
      for (const auto& [time, offset] : entries) {
        a.u64(time);
        a.u64(offset);
      }
    });
  });
}

void appendChunkIndex(Bytes& out, const ChunkIndex& c) {
  record(out, Op::kChunkIndex, [&](RecordBuilder& b) {
    b.u64(c.message_start_time);
    b.u64(c.message_end_time);
    b.u64(c.chunk_start_offset);
    b.u64(c.chunk_length);
    lengthPrefixed32(b, [&](RecordBuilder& m) {
      for (const auto& [channel, offset] : c.message_index_offsets) {
        m.u16(channel);
        m.u64(offset);
      }
    });
    b.u64(c.message_index_length);
    b.str(c.compression);
    b.u64(c.compressed_size);
    b.u64(c.uncompressed_size);
  });
}

void appendStatistics(Bytes& out, const Statistics& s) {
  record(out, Op::kStatistics, [&](RecordBuilder& b) {
    b.u64(s.message_count);
    b.u16(s.schema_count);
    b.u32(s.channel_count);
    b.u32(s.attachment_count);
    b.u32(s.metadata_count);
    b.u32(s.chunk_count);
    b.u64(s.message_start_time);
    b.u64(s.message_end_time);
    lengthPrefixed32(b, [&](RecordBuilder& m) {
      for (const auto& [channel, count] : s.channel_message_counts) {
        m.u16(channel);
        m.u64(count);
      }
    });
  });
}

void appendSummaryOffset(Bytes& out, Op group, std::uint64_t start, std::uint64_t length) {
  record(out, Op::kSummaryOffset, [&](RecordBuilder& b) {
    b.u8(static_cast<std::uint8_t>(group));
    b.u64(start);
    b.u64(length);
  });
}

void appendDataEnd(Bytes& out, std::uint32_t data_crc) {
  record(out, Op::kDataEnd, [&](RecordBuilder& b) { b.u32(data_crc); });
}

std::uint64_t RecordParser::le(int n) {
  if (remaining() < static_cast<std::size_t>(n)) throw McapFormatError("record field runs past its end");
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(in_[pos_ + static_cast<std::size_t>(i)]) << (8 * i);
  pos_ += static_cast<std::size_t>(n);
  return v;
}

std::span<const std::uint8_t> RecordParser::take(std::uint64_t n) {
  if (n > remaining()) throw McapFormatError("record field runs past its end");
  auto s = in_.subspan(pos_, static_cast<std::size_t>(n));
  pos_ += static_cast<std::size_t>(n);
  return s;
}

std::string RecordParser::str() {
  const auto s = take(u32());
  return {s.begin(), s.end()};
}

Bytes RecordParser::bytes32() {
  const auto s = take(u32());
  return {s.begin(), s.end()};
}

Schema parseSchema(std::span<const std::uint8_t> content) {
  RecordParser p(content);
  Schema s;
  s.id = p.u16();
  s.name = p.str();
  s.encoding = p.str();
  s.data = p.bytes32();
  return s;
}

Channel parseChannel(std::span<const std::uint8_t> content) {
  RecordParser p(content);
  Channel c;
  c.id = p.u16();
  c.schema_id = p.u16();
  c.topic = p.str();
  c.message_encoding = p.str();
  RecordParser m(p.take(p.u32()));
  while (m.remaining() > 0) {
    std::string k = m.str();
    c.metadata[k] = m.str();
  }
  return c;
}

Message parseMessage(std::span<const std::uint8_t> content) {
  RecordParser p(content);
  Message m;
  m.channel_id = p.u16();
  m.sequence = p.u32();
  m.log_time_ns = p.u64();
  m.publish_time_ns = p.u64();
  const auto rest = p.rest();
  m.data.assign(rest.begin(), rest.end());
  return m;
}

ChunkIndex parseChunkIndex(std::span<const std::uint8_t> content) {
  RecordParser p(content);
  ChunkIndex c;
  c.message_start_time = p.u64();
  c.message_end_time = p.u64();
  c.chunk_start_offset = p.u64();
  c.chunk_length = p.u64();
  c.message_index_offsets = parseMapU16<std::uint64_t>(p, [](RecordParser& e) { return e.u64(); });
  c.message_index_length = p.u64();
  c.compression = p.str();
  c.compressed_size = p.u64();
  c.uncompressed_size = p.u64();
  return c;
}

Statistics parseStatistics(std::span<const std::uint8_t> content) {
  RecordParser p(content);
  Statistics s;
  s.message_count = p.u64();
  s.schema_count = p.u16();
  s.channel_count = p.u32();
  s.attachment_count = p.u32();
  s.metadata_count = p.u32();
  s.chunk_count = p.u32();
  s.message_start_time = p.u64();
  s.message_end_time = p.u64();
  s.channel_message_counts = parseMapU16<std::uint64_t>(p, [](RecordParser& e) { return e.u64(); });
  return s;
}

}  // namespace intent::recording
