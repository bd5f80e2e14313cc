// The MCAP container on its own: what the writer writes, the reader reads back; a file cut at
// any byte is read up to its last whole chunk and never crashes the reader; corruption is
// caught by the CRCs; repair gives a complete file. (@mcap/core checks the same files
// independently: tests/mcap/read_recording.mjs.)
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "intent/mcap/crc32.h"
#include "intent/mcap/mcap_reader.h"
#include "intent/mcap/mcap_writer.h"

namespace intent::recording {
namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("intent_mcap_" + std::to_string(::getpid()) + "_" + name)).string();
}

Bytes readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeAll(const std::string& path, const Bytes& b) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

Bytes payload(std::uint64_t i) {
  const std::string s = "message " + std::to_string(i);
  return {s.begin(), s.end()};
}

// 3.5 s of messages on two channels at 20 Hz: four chunks at 1 s each.
std::string writeSample(const std::string& name, bool finish = true) {
  const std::string path = tempPath(name);
  McapWriter w(path);
  w.start();
  const auto schema = w.addSchema("test.Thing", "jsonschema", Bytes{'{', '}'});
  const auto a = w.addChannel(schema, "/a", "json", {{"k", "v"}});
  const auto b = w.addChannel(schema, "/b", "json");
  for (std::uint64_t i = 0; i < 70; ++i) w.write(i % 2 ? b : a, i * 50'000'000, i * 50'000'000, payload(i));
  if (finish) w.finish();
  return path;
}

TEST(Crc32, KnownValue) {
  const std::string s = "123456789";  // the CRC-32 check value
  EXPECT_EQ(crc32Update(0, {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()}), 0xCBF43926u);
  const auto* p = reinterpret_cast<const std::uint8_t*>(s.data());
  EXPECT_EQ(crc32Update(crc32Update(0, {p, 4}), {p + 4, 5}), 0xCBF43926u);
}

TEST(Mcap, RoundTripWithSummary) {
  const std::string path = writeSample("roundtrip.mcap");
  const McapContents c = readMcap(path);
  EXPECT_FALSE(c.truncated);
  EXPECT_TRUE(c.has_summary);
  ASSERT_EQ(c.messages.size(), 70u);
  EXPECT_EQ(c.chunks, 4u);
  EXPECT_EQ(c.chunk_indexes.size(), 4u);
  EXPECT_EQ(c.message_indexes, 8u);  // two channels in each chunk
  ASSERT_TRUE(c.statistics);
  EXPECT_EQ(c.statistics->message_count, 70u);
  EXPECT_EQ(c.statistics->channel_message_counts.at(1), 35u);
  EXPECT_EQ(c.statistics->message_end_time, 69u * 50'000'000);
  EXPECT_EQ(c.channels.at(1).metadata.at("k"), "v");
  for (std::uint64_t i = 0; i < 70; ++i) {
    EXPECT_EQ(c.messages[i].data, payload(i));
    EXPECT_EQ(c.messages[i].sequence, i / 2);
  }
  for (const auto& ci : c.chunk_indexes) {
    EXPECT_LT(ci.message_end_time - ci.message_start_time, 1'000'000'000u);
    EXPECT_EQ(ci.compression, "zstd");
  }
  std::filesystem::remove(path);
}

TEST(Mcap, EveryCutReadsUpToItsLastWholeChunk) {
  const std::string path = writeSample("cut.mcap");
  const Bytes whole = readAll(path);
  const std::string cut = tempPath("cut_part.mcap");
  std::size_t last = 0;
  for (std::size_t n = 8; n < whole.size(); n += 7) {
    writeAll(cut, Bytes(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(n)));
    const McapContents c = readMcap(cut);  // never throws for a cut file
    EXPECT_TRUE(c.truncated) << n;
    EXPECT_GE(c.messages.size(), last) << "more bytes never give fewer messages";
    last = c.messages.size();
  }
  EXPECT_EQ(last, 70u);
  std::filesystem::remove(cut);
  std::filesystem::remove(path);
}

TEST(Mcap, CrashedFileIsRepaired) {
  const std::string path = writeSample("crashed.mcap", false);  // destroyed without finish(): the last chunk is lost
  const McapContents before = readMcap(path);
  EXPECT_TRUE(before.truncated);
  EXPECT_FALSE(before.has_summary);
  EXPECT_EQ(before.messages.size(), 60u);  // three closed chunks of 20; the open one never reached the file
  const RepairReport r = repairMcap(path, path);
  EXPECT_TRUE(r.was_truncated);
  const McapContents after = readMcap(path);
  EXPECT_TRUE(after.has_summary);
  EXPECT_FALSE(after.truncated);
  EXPECT_EQ(after.messages.size(), 60u);
  EXPECT_EQ(after.statistics->message_count, 60u);
  std::filesystem::remove(path);
}

// fuzz_mcap_repair's findings: a channel naming a schema the file does not have, and a message
// naming a channel it does not have (a message record with no channel before it), made
// repairMcap throw std::out_of_range, which no caller expects; each is a McapFormatError naming
// what is missing, and nothing is written.
TEST(Mcap, RepairRefusesARecordNamingWhatTheFileDoesNotHave) {
  for (const char* finding :
       {"mcap_repair-unknown-schema-out-of-range", "mcap_repair-message-without-channel-out-of-range"}) {
    std::ifstream in(std::string(INTENT_FUZZ_FINDINGS_DIR) + "/" + finding, std::ios::binary);
    ASSERT_TRUE(in) << INTENT_FUZZ_FINDINGS_DIR << "/" << finding;
    const std::string input = tempPath("finding.mcap"), output = tempPath("finding-repaired.mcap");
    writeAll(input, Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
    try {
      repairMcap(input, output);
      FAIL() << finding << ": repaired";
    } catch (const McapFormatError& e) {
      EXPECT_NE(std::string(e.what()).find("which the file does not have"), std::string::npos)
          << finding << ": " << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(output)) << finding;
    EXPECT_FALSE(std::filesystem::exists(output + ".repairing")) << finding;
    std::filesystem::remove(input);
  }
}

TEST(Mcap, CorruptionIsCaughtByTheCrcs) {
  const std::string path = writeSample("corrupt.mcap");
  Bytes bytes = readAll(path);
  Bytes chunk_hit = bytes;
  chunk_hit[200] ^= 0x01;  // inside the first chunk's compressed records
  writeAll(path, chunk_hit);
  EXPECT_THROW(readMcap(path), McapFormatError);
  Bytes summary_hit = bytes;
  summary_hit[bytes.size() - 60] ^= 0x01;  // inside the summary offsets
  writeAll(path, summary_hit);
  EXPECT_THROW(readMcap(path), McapFormatError);
  std::filesystem::remove(path);
}

// A long recording: every chunk's index reaches the summary from the scratch file (more than
// one 64 KiB block of them), the summary CRC holds, and no scratch file is left beside it.
TEST(Mcap, ChunkIndexesOfALongRecordingComeBackFromTheScratchFile) {
  const std::filesystem::path dir = tempPath("long_dir");
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "long.mcap").string();
  {
    McapWriterParams params;
    params.chunk_duration_ns = 1'000'000;  // 1 ms: a chunk a message
    McapWriter w(path, params);
    const auto schema = w.addSchema("test.Thing", "jsonschema", Bytes{'{', '}'});
    const auto a = w.addChannel(schema, "/a", "json");
    for (std::uint64_t i = 0; i < 1200; ++i) w.write(a, i * 1'000'000, i * 1'000'000, payload(i));
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1) << "the scratch file is unlinked";
    w.finish();
  }
  const McapContents c = readMcap(path);
  EXPECT_FALSE(c.truncated);
  EXPECT_TRUE(c.has_summary);
  ASSERT_EQ(c.chunk_indexes.size(), 1200u);
  EXPECT_EQ(c.chunks, 1200u);
  for (std::uint64_t i = 0; i < 1200; ++i) {
    EXPECT_EQ(c.chunk_indexes[i].message_start_time, i * 1'000'000) << i;
    EXPECT_EQ(c.chunk_indexes[i].message_index_offsets.size(), 1u) << i;
  }
  ASSERT_EQ(c.messages.size(), 1200u);
  EXPECT_EQ(c.messages[1199].data, payload(1199));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
  std::filesystem::remove_all(dir);
}

TEST(Mcap, WriteErrorsAreReported) {
  McapWriter w("/dev/full");
  EXPECT_THROW(w.start(), McapIoError);
  EXPECT_THROW(McapWriter("/nonexistent-dir/x.mcap"), McapIoError);
}

}  // namespace
}  // namespace intent::recording
