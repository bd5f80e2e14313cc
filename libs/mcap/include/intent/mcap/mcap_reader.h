#pragma once
// Reads an MCAP file front to back, the way a streaming reader does, checking as it goes: the
// magic, each chunk's CRC (after zstd decompression), the data section CRC, the summary CRC. A
// file cut short (a crash, kill -9) is not an error: reading stops at the last whole record and
// `truncated` says so; repairMcap() then writes a complete file from what was read.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "intent/mcap/mcap_records.h"
#include "intent/mcap/mcap_writer.h"

namespace intent::recording {

struct McapContents {
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  std::vector<Message> messages;  // in file order
  std::size_t chunks = 0;
  std::size_t message_indexes = 0;
  bool truncated = false;    // ended before the footer (no summary, or a cut chunk)
  bool has_summary = false;  // a footer whose summary CRC matched
  std::optional<Statistics> statistics;
  std::vector<ChunkIndex> chunk_indexes;  // from the summary

  const Channel* channel(const std::string& topic) const;
};

// Throws McapFormatError on anything that is not a cut-short MCAP file (bad magic, a CRC
// mismatch, a record that contradicts the spec), McapIoError when the file cannot be read.
McapContents readMcap(const std::string& path);

struct RepairReport {
  std::size_t messages = 0, chunks_before = 0;
  bool was_truncated = false;
};

// Rewrites `in` as a complete file at `out` (chunked, indexed, with summary). in may equal out.
RepairReport repairMcap(const std::string& in, const std::string& out, McapWriterParams params = {});

}  // namespace intent::recording
