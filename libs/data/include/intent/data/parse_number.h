#pragma once
// Numbers read from data files: finite or an error naming file, line and field.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace intent::data {

// text, spaces around it ignored; throws DataFileError "<what> is not a finite number: '...'".
double parseFiniteNumber(std::string_view text, const std::string& path, std::size_t line, const std::string& what);

// The same, and a whole number of magnitude below 9e15 ("<what> must be an integer").
std::int64_t parseInteger(std::string_view text, const std::string& path, std::size_t line, const std::string& what);

}  // namespace intent::data
