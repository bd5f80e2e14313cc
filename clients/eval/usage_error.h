#pragma once
// A bad command line that CLI11's own rules (excludes, needs, IsMember, Range) cannot express:
// a rule between option values, or a value only the data can refuse. Printed as CLI11 prints
// its own errors, and the exit code the same: 2.

#include <cstdio>
#include <string>

namespace intent::eval_cli {

inline int usageError(const std::string& problem) {
  std::fprintf(stderr, "intent-eval: %s\nRun with --help for more information.\n", problem.c_str());
  return 2;
}

}  // namespace intent::eval_cli
