#pragma once
// The few CBOR (RFC 8949) items the compact stream writes, appended to a byte string: unsigned
// and negative integers, text, arrays and maps of known length, and doubles. Integers take the
// shortest head (a value under 24 is one byte), which is what makes small deltas small.

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace intent::server {

class CborWriter {
 public:
  void integer(std::int64_t v) {
    if (v >= 0) head(0, static_cast<std::uint64_t>(v));
    else head(1, static_cast<std::uint64_t>(-(v + 1)));
  }
  void text(std::string_view s) {
    head(3, s.size());
    out_.append(s);
  }
  void array(std::size_t items) { head(4, items); }
  void map(std::size_t pairs) { head(5, pairs); }
  void boolean(bool b) { out_ += static_cast<char>(b ? 0xf5 : 0xf4); }
  void number(double v) {
    out_ += static_cast<char>(0xfb);
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    for (int shift = 56; shift >= 0; shift -= 8) out_ += static_cast<char>((bits >> shift) & 0xff);
  }
  const std::string& bytes() const { return out_; }
  std::string take() { return std::move(out_); }

 private:
  void head(int major, std::uint64_t v) {
    const auto type = static_cast<std::uint8_t>(major << 5);
    if (v < 24) {
      out_ += static_cast<char>(type | v);
    } else if (v <= 0xff) {
      out_ += static_cast<char>(type | 24);
      out_ += static_cast<char>(v);
    } else if (v <= 0xffff) {
      out_ += static_cast<char>(type | 25);
      for (int shift = 8; shift >= 0; shift -= 8) out_ += static_cast<char>((v >> shift) & 0xff);
    } else if (v <= 0xffffffffULL) {
      out_ += static_cast<char>(type | 26);
      for (int shift = 24; shift >= 0; shift -= 8) out_ += static_cast<char>((v >> shift) & 0xff);
    } else {
      out_ += static_cast<char>(type | 27);
      for (int shift = 56; shift >= 0; shift -= 8) out_ += static_cast<char>((v >> shift) & 0xff);
    }
  }
  std::string out_;
};

}  // namespace intent::server
