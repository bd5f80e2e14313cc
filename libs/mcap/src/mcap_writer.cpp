#include "intent/mcap/mcap_writer.h"

#include <fcntl.h>
#include <unistd.h>
#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <tuple>

#include "intent/mcap/crc32.h"

namespace intent::recording {

McapWriter::McapWriter(const std::string& path, McapWriterParams params) : params_(std::move(params)), path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw McapIoError("cannot open " + path + ": " + std::strerror(errno));
}

McapWriter::~McapWriter() {
  if (fd_ >= 0) ::close(fd_);
  if (index_fd_ >= 0) ::close(index_fd_);
}

namespace {

void writeAll(int fd, const std::uint8_t* data, std::size_t size, const std::string& what) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw McapIoError("cannot write " + what + ": " + (n < 0 ? std::strerror(errno) : "nothing written"));
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

void McapWriter::spillChunkIndex(const ChunkIndex& index) {
  if (index_fd_ < 0) {
    // Beside the recording (same disk, same permissions), unlinked at once: nothing to clean up
    // after a crash, and repairMcap() rebuilds the indexes from the chunks anyway.
    std::string scratch = path_ + ".index-XXXXXX";
    index_fd_ = ::mkostemp(scratch.data(), O_CLOEXEC);
    if (index_fd_ < 0) throw McapIoError("cannot create " + scratch + ": " + std::strerror(errno));
    ::unlink(scratch.c_str());
  }
  Bytes record;
  appendChunkIndex(record, index);
  writeAll(index_fd_, record.data(), record.size(), path_ + "'s chunk index scratch file");
  index_bytes_ += record.size();
}

void McapWriter::putSpilledChunkIndexes(std::uint32_t& summary_crc) {
  if (index_bytes_ == 0) return;
  Bytes block(64 * 1024);
  std::uint64_t at = 0;
  while (at < index_bytes_) {
    const ssize_t n = ::pread(index_fd_, block.data(), std::min<std::uint64_t>(block.size(), index_bytes_ - at),
                              static_cast<off_t>(at));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw McapIoError("cannot read back " + path_ +
                        "'s chunk indexes: " + (n < 0 ? std::strerror(errno) : "the scratch file is short"));
    block.resize(static_cast<std::size_t>(n));
    summary_crc = crc32Update(summary_crc, block);
    put(block, false);
    at += static_cast<std::uint64_t>(n);
    block.resize(64 * 1024);
  }
}

void McapWriter::put(const Bytes& bytes, bool data_section) {
  if (fd_ < 0) throw McapIoError(path_ + ": the recording is closed");
  try {
    writeAll(fd_, bytes.data(), bytes.size(), path_);
  } catch (const McapIoError&) {
    ::close(fd_);  // a failed write leaves the file as far as it got, and closed
    fd_ = -1;
    throw;
  }
  offset_ += bytes.size();
  if (data_section) data_crc_ = crc32Update(data_crc_, bytes);
}

void McapWriter::start() {
  if (started_) return;
  started_ = true;
  Bytes out(std::begin(kMagic), std::end(kMagic));
  appendHeader(out, params_.profile, params_.library);
  put(out, true);
}

std::uint16_t McapWriter::addSchema(const std::string& name, const std::string& encoding, Bytes data) {
  Schema s{static_cast<std::uint16_t>(schemas_.size() + 1), name, encoding, std::move(data)};
  // Also inside the chunk, so that a file cut short (no summary) still says what its messages are.
  appendSchema(chunk_records_, s);
  schemas_.push_back(std::move(s));
  return schemas_.back().id;
}

std::uint16_t McapWriter::addChannel(std::uint16_t schema_id, const std::string& topic,
                                     const std::string& message_encoding, std::map<std::string, std::string> metadata) {
  Channel c{static_cast<std::uint16_t>(channels_.size() + 1), schema_id, topic, message_encoding, std::move(metadata)};
  appendChannel(chunk_records_, c);
  channels_.push_back(std::move(c));
  stats_.channel_message_counts[channels_.back().id] = 0;
  return channels_.back().id;
}

void McapWriter::write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                       std::span<const std::uint8_t> data) {
  if (channel_id == 0 || channel_id > channels_.size()) throw std::invalid_argument("unknown MCAP channel");
  if (chunk_has_messages_ && log_time_ns - chunk_start_ >= params_.chunk_duration_ns) closeChunk();
  if (!chunk_has_messages_) {
    chunk_start_ = log_time_ns;
    chunk_has_messages_ = true;
  }
  chunk_end_ = std::max(chunk_end_, log_time_ns);
  chunk_index_[channel_id].emplace_back(log_time_ns, chunk_records_.size());
  Message m{channel_id, sequence_[channel_id]++, log_time_ns, publish_time_ns, Bytes(data.begin(), data.end())};
  appendMessage(chunk_records_, m);

  if (stats_.message_count == 0 || log_time_ns < stats_.message_start_time) stats_.message_start_time = log_time_ns;
  stats_.message_end_time = std::max(stats_.message_end_time, log_time_ns);
  ++stats_.message_count;
  ++stats_.channel_message_counts[channel_id];
  if (chunk_records_.size() >= params_.chunk_bytes) closeChunk();
}

void McapWriter::closeChunk() {
  if (chunk_records_.empty()) return;
  start();
  Bytes compressed(ZSTD_compressBound(chunk_records_.size()));
  const std::size_t n = ZSTD_compress(compressed.data(), compressed.size(), chunk_records_.data(),
                                      chunk_records_.size(), params_.zstd_level);
  if (ZSTD_isError(n)) throw McapIoError(std::string("zstd: ") + ZSTD_getErrorName(n));
  compressed.resize(n);

  ChunkIndex index;
  index.message_start_time = chunk_has_messages_ ? chunk_start_ : 0;
  index.message_end_time = chunk_has_messages_ ? chunk_end_ : 0;
  index.chunk_start_offset = offset_;
  index.compression = "zstd";
  index.compressed_size = compressed.size();
  index.uncompressed_size = chunk_records_.size();
  Bytes out;
  appendChunk(out, index.message_start_time, index.message_end_time, chunk_records_.size(),
              crc32Update(0, chunk_records_), "zstd", compressed);
  index.chunk_length = out.size();
  for (const auto& [channel, entries] : chunk_index_) {
    index.message_index_offsets[channel] = offset_ + out.size();
    appendMessageIndex(out, channel, entries);
  }
  index.message_index_length = out.size() - index.chunk_length;
  put(out, true);  // one write: the chunk is on disk whole or (after a crash mid-write) cut, never half-indexed

  spillChunkIndex(index);
  ++stats_.chunk_count;
  chunk_records_.clear();
  chunk_index_.clear();
  chunk_has_messages_ = false;
  chunk_start_ = chunk_end_ = 0;
}

void McapWriter::finish() {
  if (finished_) return;
  start();
  closeChunk();
  finished_ = true;
  Bytes data_end;
  appendDataEnd(data_end, data_crc_);
  put(data_end, false);

  // Summary: one group per record type, each located by a summary offset record. Written in
  // three parts: schemas, channels and statistics; the chunk indexes, copied from the scratch
  // file; the summary offsets and the footer. The summary CRC runs over all three.
  const std::uint64_t summary_start = offset_;
  Bytes summary;
  std::vector<std::tuple<Op, std::uint64_t, std::uint64_t>> groups;
  const auto group = [&](Op op, auto&& fill) {
    const std::uint64_t start = summary.size();
    fill();
    if (summary.size() > start) groups.emplace_back(op, summary_start + start, summary.size() - start);
  };
  group(Op::kSchema, [&] {
    for (const auto& s : schemas_) appendSchema(summary, s);
  });
  group(Op::kChannel, [&] {
    for (const auto& c : channels_) appendChannel(summary, c);
  });
  stats_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  stats_.channel_count = static_cast<std::uint32_t>(channels_.size());
  group(Op::kStatistics, [&] { appendStatistics(summary, stats_); });
  std::uint32_t crc = crc32Update(0, summary);
  put(summary, false);
  if (index_bytes_ > 0) groups.emplace_back(Op::kChunkIndex, offset_, index_bytes_);
  putSpilledChunkIndexes(crc);

  Bytes tail;
  const std::uint64_t summary_offset_start = offset_;
  for (const auto& [op, start, length] : groups) appendSummaryOffset(tail, op, start, length);
  // Footer: the summary CRC covers the summary, the summary offsets and the footer up to itself.
  RecordBuilder footer;
  footer.u8(static_cast<std::uint8_t>(Op::kFooter));
  footer.u64(8 + 8 + 4);
  footer.u64(summary_start);
  footer.u64(summary_offset_start);
  crc = crc32Update(crc, tail);
  crc = crc32Update(crc, footer.buffer());
  footer.u32(crc);
  tail.insert(tail.end(), footer.buffer().begin(), footer.buffer().end());
  tail.insert(tail.end(), std::begin(kMagic), std::end(kMagic));
  put(tail, false);
  ::close(fd_);
  fd_ = -1;
  if (index_fd_ >= 0) ::close(index_fd_);
  index_fd_ = -1;
}

}  // namespace intent::recording
