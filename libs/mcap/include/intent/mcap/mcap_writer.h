#pragma once
// Writes an MCAP file the way Rerun and Foxglove want it: every message inside a
// zstd-compressed chunk with its CRC, a message index per channel after each chunk, and at the
// end a summary section (schemas, channels, statistics, chunk indexes) with summary offsets and
// a footer. Crash-safe by construction: a chunk reaches the file in one write() once it spans
// chunk_duration_ns of log time (or chunk_bytes), so after kill -9 everything up to the last
// closed chunk is on disk; repairMcap() rebuilds the missing summary. Memory stays flat however
// long the recording: the summary's chunk indexes wait in an unlinked scratch file beside the
// recording (gone with the process, whatever way it ends), not in memory.

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "intent/mcap/mcap_records.h"

namespace intent::recording {

// A write or open that failed (full disk, I/O error); the file is left as far as it got.
struct McapIoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct McapWriterParams {
  std::uint64_t chunk_duration_ns = 1'000'000'000;  // log time one chunk may span (1 s)
  std::size_t chunk_bytes = 4u << 20;               // uncompressed bytes after which a chunk closes
  int zstd_level = 3;                               // 1 (fast) .. 19 (small)
  std::string profile;                              // MCAP profile; "" for none
  std::string library = "intent";
};

class McapWriter {
 public:
  // Opens (creates or truncates) path; throws McapIoError. Writes nothing yet: the first byte
  // goes out with start(), so that every write error surfaces where writes happen.
  McapWriter(const std::string& path, McapWriterParams params = {});
  ~McapWriter();  // closes the file without a summary unless finish() ran (as a crash would)
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  void start();  // magic and header
  std::uint16_t addSchema(const std::string& name, const std::string& encoding, Bytes data);
  std::uint16_t addChannel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                           std::map<std::string, std::string> metadata = {});
  // log_time_ns must not go backwards (replay and the chunk indexes rely on it).
  void write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
             std::span<const std::uint8_t> data);
  void closeChunk();  // writes the open chunk, if it has any record
  void finish();      // closes the chunk, writes data end, summary and footer; closes the file

  std::uint64_t messages() const { return stats_.message_count; }
  std::uint64_t bytesWritten() const { return offset_; }

 private:
  void put(const Bytes& bytes, bool data_section);
  void spillChunkIndex(const ChunkIndex& index);
  void putSpilledChunkIndexes(std::uint32_t& summary_crc);

  McapWriterParams params_;
  std::string path_;
  int fd_ = -1;
  std::uint64_t offset_ = 0;    // file bytes written so far
  std::uint32_t data_crc_ = 0;  // over magic, header and the data section, as the spec's readers check
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::map<std::uint16_t, std::uint32_t> sequence_;
  // The open chunk.
  Bytes chunk_records_;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  bool chunk_has_messages_ = false;
  // The summary's chunk index records, encoded as chunks close (about 210 bytes a chunk, 0.75 MB an
  // hour at one chunk a second: in memory that was the soak's slow heap growth) and appended to
  // an unlinked scratch file (index_fd_, opened with the first chunk) until finish() copies them.
  int index_fd_ = -1;
  std::uint64_t index_bytes_ = 0;
  Statistics stats_;
  bool started_ = false, finished_ = false;
};

}  // namespace intent::recording
