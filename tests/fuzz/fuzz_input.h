#pragma once
// Helpers for the libFuzzer targets: the readers under test take file paths, so each input is
// written to a file of this process's own (no two fuzzing processes share one), and a refusal
// the reader documents is the expected outcome, anything else (a crash, an undocumented
// exception, a sanitizer report) is a finding.

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <string_view>

namespace intent::fuzz {

inline std::string_view text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A file in $TMPDIR (or /tmp) named after the process and a tag, rewritten for every input.
class InputFile {
 public:
  explicit InputFile(const std::string& tag, const std::string& suffix = "") {
    const char* dir = std::getenv("TMPDIR");
    path_ = std::string(dir && *dir ? dir : "/tmp") + "/intent-fuzz-" + std::to_string(::getpid()) + "-" + tag + suffix;
  }
  ~InputFile() { std::remove(path_.c_str()); }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  const std::string& write(std::string_view bytes) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return path_;
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// An input the reader opens by path, kept in memory (memfd) and named /proc/self/fd/N: no
// directory entry is created, written through a stream or removed per input, which was a fifth
// of the data-file targets' time (perf, fuzz_wildtrack_calibration). For a reader that only
// reads; a writer that renames its output into place needs an InputFile.
class MemoryInput {
 public:
  explicit MemoryInput(const char* tag) : fd_(::memfd_create(tag, MFD_CLOEXEC)) {
    if (fd_ < 0) __builtin_trap();  // not a finding of the code under test: the harness cannot run
    path_ = "/proc/self/fd/" + std::to_string(fd_);
  }
  ~MemoryInput() { ::close(fd_); }
  MemoryInput(const MemoryInput&) = delete;
  MemoryInput& operator=(const MemoryInput&) = delete;

  const std::string& write(std::string_view bytes) {
    if (::ftruncate(fd_, 0) != 0) __builtin_trap();
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::pwrite(fd_, bytes.data() + done, bytes.size() - done, static_cast<off_t>(done));
      if (n <= 0) __builtin_trap();
      done += static_cast<std::size_t>(n);
    }
    return path_;
  }
  const std::string& path() const { return path_; }

 private:
  int fd_;
  std::string path_;
};

}  // namespace intent::fuzz
