#pragma once
// One line per event on stderr: "2026-12-12T08:50:01.123Z INFO  listening on ...". The logger
// is an object the service owns and passes down (no global logger); lines from different
// threads never interleave.

#include <mutex>
#include <string_view>

namespace intent::observability {

enum class LogLevel { kDebug = 0, kInfo = 1, kWarn = 2, kError = 3 };

class Log {
 public:
  explicit Log(LogLevel threshold = LogLevel::kInfo) : threshold_(threshold) {}
  void write(LogLevel level, std::string_view message);
  // Lets callers skip building a message nobody will see (per-request debug lines).
  bool enabled(LogLevel level) const { return level >= threshold_; }
  void debug(std::string_view m) { write(LogLevel::kDebug, m); }
  void info(std::string_view m) { write(LogLevel::kInfo, m); }
  void warn(std::string_view m) { write(LogLevel::kWarn, m); }
  void error(std::string_view m) { write(LogLevel::kError, m); }

 private:
  LogLevel threshold_;
  std::mutex mutex_;
};

}  // namespace intent::observability
