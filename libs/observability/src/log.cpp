#include "intent/observability/log.h"

#include <chrono>
#include <cstdio>
#include <ctime>

namespace intent::observability {

void Log::write(LogLevel level, std::string_view message) {
  if (level < threshold_) return;
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", &utc);
  const char* name = level == LogLevel::kDebug  ? "DEBUG"
                     : level == LogLevel::kInfo ? "INFO "
                     : level == LogLevel::kWarn ? "WARN "
                                                : "ERROR";
  std::lock_guard lock(mutex_);
  std::fprintf(stderr, "%s.%03dZ %s %.*s\n", stamp, static_cast<int>(ms), name, static_cast<int>(message.size()),
               message.data());
}

}  // namespace intent::observability
