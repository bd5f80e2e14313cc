#pragma once
// Reading a whole JSON file, with the file named in every error.

#include <string>

#include <nlohmann/json.hpp>

namespace intent::data {

// Throws DataFileError: cannot open, or not valid JSON (nlohmann's message gives the byte
// offset).
nlohmann::json readJsonFile(const std::string& path);

}  // namespace intent::data
