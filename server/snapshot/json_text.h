#pragma once
// Appends JSON values to a string exactly as nlohmann::json::dump() writes them (no spaces,
// doubles by nlohmann's own shortest round-trip digits, NaN and infinities as null), without
// building a json tree first: the per-tick JSON of 1000 agents cost more in the trees' nodes
// (allocated, then freed with the snapshot) than in writing the text.
// Objects must be written with their keys in dump()'s order (sorted); tests compare the bytes
// with dump() (tests/server/test_json_text.cpp, ParallelTick.JoinedDocumentsAreTheDocumentsDumped).

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace intent::server::json_text {

inline void number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  std::array<char, 64> buffer{};
  char* end = nlohmann::detail::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  out.append(buffer.data(), end);
}

template <typename Integer>
void integer(std::string& out, Integer v) {
  std::array<char, 24> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  out.append(buffer.data(), end);
}

// Plain printable ASCII is written as it is; anything else (escapes, UTF-8, or bytes that are
// not UTF-8, which dump() refuses) goes through dump() itself.
inline void string(std::string& out, std::string_view s) {
  for (const char c : s)
    if (c < 0x20 || c > 0x7e || c == '"' || c == '\\') {
      out += nlohmann::json(std::string(s)).dump();
      return;
    }
  out += '"';
  out += s;
  out += '"';
}

// A key and its colon: keys are the code's own literals, plain ASCII.
inline void key(std::string& out, std::string_view k) {
  out += '"';
  out += k;
  out += "\":";
}

}  // namespace intent::server::json_text
