#include "intent/mcap/mcap_reader.h"

#include <zstd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

#include "intent/mcap/crc32.h"

namespace intent::recording {

namespace {

Bytes readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw McapIoError("cannot open " + path);
  Bytes data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return data;
}

Bytes decompressChunk(std::span<const std::uint8_t> content) {
  RecordParser p(content);
  p.u64();  // message start time
  p.u64();  // message end time
  const std::uint64_t size = p.u64();
  const std::uint32_t crc = p.u32();
  const std::string compression = p.str();
  const auto records = p.take(p.u64());
  Bytes out;
  if (compression.empty()) {
    out.assign(records.begin(), records.end());
  } else if (compression == "zstd") {
    if (size > (std::uint64_t{1} << 32)) throw McapFormatError("chunk claims more than 4 GiB");
    out.resize(static_cast<std::size_t>(size));
    const std::size_t n = ZSTD_decompress(out.data(), out.size(), records.data(), records.size());
    if (ZSTD_isError(n) || n != size) throw McapFormatError("chunk does not decompress to its stated size");
  } else {
    throw McapFormatError("unsupported chunk compression '" + compression + "'");
  }
  // A zero CRC means "not computed" (spec).
  if (crc != 0 && crc32Update(0, out) != crc) throw McapFormatError("chunk CRC mismatch");
  return out;
}

void readRecords(std::span<const std::uint8_t> records, McapContents& c, bool in_chunk) {
  RecordParser p(records);
  while (p.remaining() > 0) {
    const auto op = static_cast<Op>(p.u8());
    const auto content = p.take(p.u64());
    switch (op) {
      case Op::kSchema: {
        Schema s = parseSchema(content);
        c.schemas[s.id] = std::move(s);
        break;
      }
      case Op::kChannel: {
        Channel ch = parseChannel(content);
        c.channels[ch.id] = std::move(ch);
        break;
      }
      case Op::kMessage:
        c.messages.push_back(parseMessage(content));
        break;
      default:
        if (in_chunk) throw McapFormatError("unexpected record inside a chunk");
    }
  }
}

// A complete file ends with footer and magic: check the summary CRC from there first, as an
// indexed reader would, so that a damaged length in the summary cannot pass for a cut file.
void checkSummaryFromEnd(const std::string& path, std::span<const std::uint8_t> all) {
  constexpr std::size_t kFooterRecord = 1 + 8 + 8 + 8 + 4;
  if (all.size() < 8 + kFooterRecord + 8 || std::memcmp(all.data() + all.size() - 8, kMagic, 8) != 0) return;
  const std::size_t footer = all.size() - 8 - kFooterRecord;
  RecordParser f(all.subspan(footer, kFooterRecord));
  if (f.u8() != static_cast<std::uint8_t>(Op::kFooter) || f.u64() != 20) return;
  const std::uint64_t start = f.u64();
  f.u64();
  const std::uint32_t crc = f.u32();
  if (start > footer) throw McapFormatError(path + ": footer's summary start is past the footer");
  if (start != 0 && crc != 0 && crc32Update(0, all.subspan(start, footer + 25 - start)) != crc)
    throw McapFormatError(path + ": summary CRC mismatch");
}

// A walk through the file's records, front to back.
struct RecordWalk {
  const std::string& path;
  std::span<const std::uint8_t> all;  // the whole file
  McapContents& contents;
  bool in_summary = false;
  std::uint64_t summary_start = 0;
};

// One record: its opcode and content; [start, end) is all of it in the file (opcode, length,
// content), and end is where the next one starts.
struct Record {
  Op op;
  std::span<const std::uint8_t> content;
  std::size_t start, end;
};

// The footer closes the walk: its summary start and CRC checked, and the magic after it.
void readFooter(RecordWalk& w, const Record& r) {
  McapContents& c = w.contents;
  RecordParser f(r.content);
  const std::uint64_t start = f.u64();
  f.u64();
  const std::uint32_t crc = f.u32();
  if (start != 0 && start != w.summary_start) throw McapFormatError(w.path + ": footer's summary start is wrong");
  if (start != 0 && crc != 0 &&
      crc32Update(0, w.all.subspan(w.summary_start, r.start + 9 + 16 - w.summary_start)) != crc)
    throw McapFormatError(w.path + ": summary CRC mismatch");
  if (r.end + 8 > w.all.size() || std::memcmp(w.all.data() + r.end, kMagic, 8) != 0) {
    c.truncated = true;
  } else {
    c.has_summary = start != 0;
  }
}

// Takes one top-level record into the contents; true after the footer, the file's last.
bool readTopLevel(RecordWalk& w, const Record& r) {
  McapContents& c = w.contents;
  switch (r.op) {
    case Op::kHeader:
      break;
    case Op::kChunk:
      readRecords(decompressChunk(r.content), c, true);
      ++c.chunks;
      break;
    case Op::kMessageIndex:
      ++c.message_indexes;
      break;
    case Op::kSchema:
    case Op::kChannel:
    case Op::kMessage:
      // Outside chunks: in the data section (unchunked writers) or repeated in the summary.
      if (!w.in_summary || r.op != Op::kMessage) {
        const std::size_t before = c.messages.size();
        readRecords(w.all.subspan(r.start, r.end - r.start), c, false);
        if (w.in_summary) c.messages.resize(before);
      }
      break;
    case Op::kDataEnd: {
      const std::uint32_t crc = RecordParser(r.content).u32();
      if (crc != 0 && crc32Update(0, w.all.subspan(0, r.start)) != crc)
        throw McapFormatError(w.path + ": data section CRC mismatch");
      w.in_summary = true;
      w.summary_start = r.end;
      break;
    }
    case Op::kStatistics:
      c.statistics = parseStatistics(r.content);
      break;
    case Op::kChunkIndex:
      c.chunk_indexes.push_back(parseChunkIndex(r.content));
      break;
    case Op::kFooter:
      readFooter(w, r);
      return true;
    default:
      break;  // attachments, metadata and future records: skipped, as the spec asks
  }
  return false;
}

}  // namespace

const Channel* McapContents::channel(const std::string& topic) const {
  for (const auto& [id, ch] : channels)
    if (ch.topic == topic) return &ch;
  return nullptr;
}

McapContents readMcap(const std::string& path) {
  const Bytes file = readFile(path);
  const std::span<const std::uint8_t> all(file);
  if (file.size() < 8 || std::memcmp(file.data(), kMagic, 8) != 0) throw McapFormatError(path + ": not an MCAP file");
  checkSummaryFromEnd(path, all);
  McapContents c;
  RecordWalk walk{path, all, c};
  std::size_t pos = 8;
  while (true) {
    if (file.size() - pos < 9) {
      c.truncated = true;
      break;
    }
    RecordParser head(all.subspan(pos, 9));
    const auto op = static_cast<Op>(head.u8());
    const std::uint64_t length = head.u64();
    if (length > file.size() - pos - 9) {
      c.truncated = true;  // the last record was being written when the file stopped
      break;
    }
    const Record record{op, all.subspan(pos + 9, static_cast<std::size_t>(length)), pos,
                        pos + 9 + static_cast<std::size_t>(length)};
    pos = record.end;
    if (readTopLevel(walk, record)) return c;
  }
  return c;
}

RepairReport repairMcap(const std::string& in, const std::string& out, McapWriterParams params) {
  const McapContents c = readMcap(in);
  // A channel naming a schema, or a message naming a channel, that the file does not have
  // cannot be rewritten (fuzz_mcap_repair: it escaped as std::out_of_range). Checked before
  // anything is written.
  for (const auto& [id, ch] : c.channels)
    if (ch.schema_id != 0 && c.schemas.count(ch.schema_id) == 0)
      throw McapFormatError("channel " + std::to_string(id) + " names schema " + std::to_string(ch.schema_id) +
                            ", which the file does not have");
  for (const auto& m : c.messages)
    if (c.channels.count(m.channel_id) == 0)
      throw McapFormatError("a message names channel " + std::to_string(m.channel_id) +
                            ", which the file does not have");
  RepairReport report{c.messages.size(), c.chunks, c.truncated};
  const std::string tmp = out + ".repairing";
  {
    McapWriter w(tmp, std::move(params));
    w.start();
    // Ids are given out in order by the writer; keep the file's own by registering in id order
    // (the project's files number from 1 without gaps).
    std::map<std::uint16_t, std::uint16_t> schema_id, channel_id;
    for (const auto& [id, s] : c.schemas) schema_id[id] = w.addSchema(s.name, s.encoding, s.data);
    for (const auto& [id, ch] : c.channels)
      channel_id[id] =
          w.addChannel(ch.schema_id ? schema_id.at(ch.schema_id) : 0, ch.topic, ch.message_encoding, ch.metadata);
    for (const auto& m : c.messages) w.write(channel_id.at(m.channel_id), m.log_time_ns, m.publish_time_ns, m.data);
    w.finish();
  }
  if (std::rename(tmp.c_str(), out.c_str()) != 0) throw McapIoError("cannot rename " + tmp + " to " + out);
  return report;
}

}  // namespace intent::recording
