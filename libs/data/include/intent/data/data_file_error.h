#pragma once
// A bad data file: says which file and which line, so the user can go and fix it.

#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>

namespace intent::data {

class DataFileError : public std::runtime_error {
 public:
  DataFileError(const std::string& path, std::size_t line, const std::string& problem)
      : std::runtime_error(message(path, line, problem)), path_(path), line_(line) {}
  const std::string& path() const { return path_; }
  std::size_t line() const { return line_; }  // 1-based; 0 when the whole file is the problem

 private:
  // "path:line: problem". Built with an ostringstream: g++ 12 misreports -Wrestrict on the
  // equivalent chain of string concatenations.
  static std::string message(const std::string& path, std::size_t line, const std::string& problem) {
    std::ostringstream out;
    out << path;
    if (line > 0) out << ':' << line;
    out << ": " << problem;
    return out.str();
  }

  std::string path_;
  std::size_t line_;
};

}  // namespace intent::data
