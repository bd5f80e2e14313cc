#include "intent/data/parse_number.h"

#include <cmath>

#include "common/finite_number.h"
#include "intent/data/data_file_error.h"

namespace intent::data {

double parseFiniteNumber(std::string_view text, const std::string& path, std::size_t line, const std::string& what) {
  if (const auto value = toFiniteNumber(text)) return *value;
  const std::size_t b = text.find_first_not_of(" \t\r"), e = text.find_last_not_of(" \t\r");
  const std::string_view t = b == std::string_view::npos ? std::string_view() : text.substr(b, e - b + 1);
  throw DataFileError(path, line, what + " is not a finite number: '" + std::string(t) + "'");
}

std::int64_t parseInteger(std::string_view text, const std::string& path, std::size_t line, const std::string& what) {
  const double v = parseFiniteNumber(text, path, line, what);
  if (v != std::floor(v) || std::abs(v) > 9.0e15)
    throw DataFileError(path, line, what + " must be an integer, got '" + std::string(text) + "'");
  return static_cast<std::int64_t>(v);
}

}  // namespace intent::data
