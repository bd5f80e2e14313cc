#pragma once
// Where the tests find the third-party data sets (PETS09-S2L1, WILDTRACK, ...): INTENT_DATA_DIR,
// which CMake sets for every test that reads them (-DINTENT_DATA_DIR, default ../shared/data
// beside the checkout), else ../shared/data from the working directory. A test that needs a data
// set skips, naming where it looked, when the set is not there.

#include <cstdlib>
#include <filesystem>
#include <string>

namespace intent::test {

inline std::string dataDir() {
  const char* env = std::getenv("INTENT_DATA_DIR");
  return env ? env : "../shared/data";
}

// dataDir() when `file` (a path relative to it) exists there, "" when it does not.
inline std::string dataDirWith(const std::string& file) {
  const std::string dir = dataDir();
  return std::filesystem::exists(dir + "/" + file) ? dir : std::string();
}

}  // namespace intent::test
