#include "intent/data/json_file.h"

#include <fstream>

#include "intent/data/data_file_error.h"

namespace intent::data {

nlohmann::json readJsonFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DataFileError(path, 0, "cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number too large for a double (1e999: found by
    // fuzz_goals_json, it escaped as an uncaught exception).
    throw DataFileError(path, 0, std::string("not valid JSON: ") + e.what());
  }
}

}  // namespace intent::data
