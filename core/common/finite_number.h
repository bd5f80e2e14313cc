#pragma once
// A whole string as one finite number, or nothing: what every command-line option and data
// reader here accepts ("1.5", "-2", "+3"; not "1.5m", "nan", "inf", ""). Surrounding blanks
// are ignored.

#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>

namespace intent {

inline std::optional<double> toFiniteNumber(std::string_view text) {
  const std::size_t b = text.find_first_not_of(" \t\r"), e = text.find_last_not_of(" \t\r");
  if (b == std::string_view::npos) return std::nullopt;
  std::string_view t = text.substr(b, e - b + 1);
  if (t.size() > 1 && t.front() == '+') t.remove_prefix(1);  // from_chars takes no sign but '-'
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace intent
