#pragma once
// Every program's command line is a CLI::App (CLI11): --help, typed values, ranges and the
// error naming the option come from the library. What the programs here add: a number must be
// finite ("nan" and "inf" are refused, as the data readers refuse them), and a bad command
// line prints the error (naming the option) and "Run with --help for more information." on
// stderr and exits 2.

#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "common/finite_number.h"

namespace intent::cli {

// For a double option: the whole text one finite number.
inline CLI::Validator finite() {
  return CLI::Validator(
      [](std::string& text) {
        return toFiniteNumber(text) ? std::string() : "must be a finite number, got '" + text + "'";
      },
      "FINITE");
}

// For a double option: a finite number above 0, or at or above 0.
inline CLI::Validator positive() {
  return CLI::Validator(
      [](std::string& text) {
        const auto v = toFiniteNumber(text);
        return v && *v > 0.0 ? std::string() : "must be a finite number above 0, got '" + text + "'";
      },
      "POSITIVE");
}
inline CLI::Validator nonNegative() {
  return CLI::Validator(
      [](std::string& text) {
        const auto v = toFiniteNumber(text);
        return v && *v >= 0.0 ? std::string() : "must be a finite number at or above 0, got '" + text + "'";
      },
      "NONNEGATIVE");
}

// For an unsigned option: digits only (CLI11 2.1 reads "-1" into an unsigned as 2^64 - 1).
inline CLI::Validator digits() {
  return CLI::Validator(
      [](std::string& text) {
        const bool ok = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        return ok ? std::string() : "must be a non-negative integer, got '" + text + "'";
      },
      "DIGITS");
}

// For a path option: not empty.
inline CLI::Validator nonEmpty() {
  return CLI::Validator([](std::string& text) { return text.empty() ? std::string("must not be empty") : ""; },
                        "NONEMPTY");
}

// Parses argv into app. Returns nothing when the program goes on; otherwise its exit code: 0
// after --help (printed on stdout), 2 after a bad command line.
inline std::optional<int> parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::Success& e) {  // --help
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
}

// A bad command line that CLI11's own rules (excludes, needs, IsMember, Range) cannot express:
// printed as CLI11 prints its own errors ("program: problem" and the pointer to --help), and the
// same exit code, 2.
inline int refuse(const std::string& program, const std::string& problem) {
  std::cerr << program << ": " << problem << "\nRun with --help for more information.\n";
  return 2;
}

}  // namespace intent::cli
