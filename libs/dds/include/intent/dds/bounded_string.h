#pragma once
// The IDL's bounded strings (char[N], NUL-terminated on our side): what every intentd topic's
// names (site, server, robot, camera) go through. Writing cuts to N - 1 bytes; reading stops at
// the bound, since a hostile peer's name need not be terminated within it.

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <string>

namespace intent::dds {

template <std::size_t N>
void copyBounded(char (&to)[N], const std::string& from) {
  const std::size_t n = std::min(from.size(), N - 1);
  std::memcpy(to, from.data(), n);
  to[n] = '\0';
}

template <std::size_t N>
std::string fromBounded(const char (&from)[N]) {
  return std::string(from, strnlen(from, N));  // strnlen: POSIX
}

}  // namespace intent::dds
