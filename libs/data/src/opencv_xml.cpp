#include "intent/data/opencv_xml.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string_view>

#include "intent/data/data_file_error.h"
#include "intent/data/parse_number.h"

namespace intent::data {

namespace {

using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

// "<key>: problem", with an ostringstream: g++ 12 misreports -Wrestrict on chains of string
// concatenations that start from a literal.
std::string nodeProblem(std::string_view key, const std::string& problem) {
  std::ostringstream out;
  out << '<' << key << ">: " << problem;
  return out.str();
}

// "<a>" or "<a><b>".
std::string tags(std::string_view a, std::string_view b = {}) {
  std::ostringstream out;
  out << '<' << a << '>';
  if (!b.empty()) out << '<' << b << '>';
  return out.str();
}

std::size_t lineOf(const XMLNode& node) { return static_cast<std::size_t>(std::max(node.GetLineNum(), 0)); }

std::size_t lineAt(std::string_view text, std::size_t offset) {
  return 1 +
         static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

constexpr std::string_view kBlanks = " \t\r\n";

// A node's numbers: the whitespace-separated words of its text children (comments skipped).
std::vector<double> listNumbers(const XMLElement& node, std::string_view key, const std::string& path) {
  std::vector<double> values;
  for (const XMLNode* child = node.FirstChild(); child != nullptr; child = child->NextSibling()) {
    if (child->ToComment() != nullptr) continue;
    if (child->ToText() == nullptr) {
      const XMLElement* element = child->ToElement();
      throw DataFileError(
          path, lineOf(*child),
          nodeProblem(key, element != nullptr ? tags(element->Name()) + " inside a list of numbers"
                                              : std::string("unexpected markup inside a list of numbers")));
    }
    // tinyxml2 numbers a text node by its first non-blank character's line.
    const std::string_view text = child->Value();
    const std::size_t first = text.find_first_not_of(kBlanks);
    for (std::size_t b = first; b != std::string_view::npos;) {
      const std::size_t e = std::min(text.find_first_of(kBlanks, b), text.size());
      const std::size_t line =
          lineOf(*child) + static_cast<std::size_t>(std::count(text.begin() + static_cast<std::ptrdiff_t>(first),
                                                               text.begin() + static_cast<std::ptrdiff_t>(b), '\n'));
      values.push_back(parseFiniteNumber(text.substr(b, e - b), path, line, tags(key)));
      b = text.find_first_not_of(kBlanks, e);
    }
  }
  return values;
}

// The one child <name> of an opencv-matrix node, or an error.
const XMLElement& matrixPart(const XMLElement& node, const char* name, std::string_view key, const std::string& path) {
  const XMLElement* part = node.FirstChildElement(name);
  if (part == nullptr) throw DataFileError(path, lineOf(node), nodeProblem(key, "opencv-matrix without " + tags(name)));
  if (const XMLElement* again = part->NextSiblingElement(name))
    throw DataFileError(path, lineOf(*again), nodeProblem(key, tags(name) + " given twice"));
  return *part;
}

std::int64_t matrixSide(const XMLElement& node, const char* name, std::string_view key, const std::string& path) {
  const XMLElement& part = matrixPart(node, name, key, path);
  const char* text = part.GetText();
  const std::string what = tags(key, name);
  const std::int64_t side = parseInteger(text != nullptr ? text : "", path, lineOf(part), what);
  if (side < 1 || side > 1'000'000) throw DataFileError(path, lineOf(part), what + " must be 1..1000000");
  return side;
}

// rows x cols numbers in <data>; dt "d" (double) or "f" (float: rounded to float, as OpenCV
// stored them), one channel.
std::vector<double> matrixNumbers(const XMLElement& node, std::string_view key, const std::string& path) {
  const std::int64_t rows = matrixSide(node, "rows", key, path), cols = matrixSide(node, "cols", key, path);
  const XMLElement& dt = matrixPart(node, "dt", key, path);
  const std::string type = dt.GetText() != nullptr ? dt.GetText() : "";
  const std::size_t b = type.find_first_not_of(kBlanks), e = type.find_last_not_of(kBlanks);
  const std::string trimmed = b == std::string::npos ? "" : type.substr(b, e - b + 1);
  if (trimmed != "d" && trimmed != "f")
    throw DataFileError(path, lineOf(dt), nodeProblem(key, "<dt> '" + trimmed + "' is not read (only d or f)"));
  const XMLElement& data = matrixPart(node, "data", key, path);
  std::vector<double> values = listNumbers(data, key, path);
  if (static_cast<std::int64_t>(values.size()) != rows * cols) {
    std::ostringstream problem;
    problem << "<data> holds " << values.size() << " numbers, rows x cols is " << rows << " x " << cols;
    throw DataFileError(path, lineOf(data), nodeProblem(key, problem.str()));
  }
  if (trimmed == "f")
    for (double& v : values) {
      if (std::abs(v) > static_cast<double>(FLT_MAX))
        throw DataFileError(path, lineOf(data), nodeProblem(key, "a number beyond float's range"));
      v = static_cast<double>(static_cast<float>(v));
    }
  return values;
}

}  // namespace

struct OpenCvXmlFile::Parsed {
  tinyxml2::XMLDocument doc;
  const XMLElement* root = nullptr;
};

OpenCvXmlFile::OpenCvXmlFile(const std::string& path) : path_(path), parsed_(std::make_unique<Parsed>()) {
  std::ifstream in(path, std::ios::binary);
  if (!std::filesystem::is_regular_file(path) || !in) throw DataFileError(path, 0, "cannot open");
  // Sized from the file, not a 1 MiB buffer per file: fuzz_wildtrack_calibration spent most of
  // its time allocating and zeroing that.
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) throw DataFileError(path, 0, "cannot open");
  if (size > kMaxBytes) throw DataFileError(path, 0, "larger than 1 MiB: not a calibration file");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  // tinyxml2 would stop at a NUL and read the rest as missing.
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos)
    throw DataFileError(path, lineAt(text, nul), "a NUL byte: not an XML text file");
  tinyxml2::XMLDocument& doc = parsed_->doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    // ErrorStr() is "Error=NAME ErrorID=N (0xN) Line number=N[: detail]": keep the detail.
    const std::string full = doc.ErrorStr() != nullptr ? doc.ErrorStr() : "";
    const std::size_t at = full.find("Line number="), colon = at == std::string::npos ? at : full.find(": ", at);
    std::ostringstream problem;
    problem << "not well-formed XML (" << doc.ErrorName();
    if (colon != std::string::npos) problem << ": " << full.substr(colon + 2);
    problem << ')';
    throw DataFileError(path, static_cast<std::size_t>(std::max(doc.ErrorLineNum(), 0)), problem.str());
  }
  parsed_->root = doc.RootElement();
  if (parsed_->root == nullptr) throw DataFileError(path, 0, "no XML element: expected <opencv_storage>");
  if (std::string_view(parsed_->root->Name()) != "opencv_storage")
    throw DataFileError(path, lineOf(*parsed_->root),
                        "the root element is " + tags(parsed_->root->Name()) + ", expected <opencv_storage>");
}

OpenCvXmlFile::~OpenCvXmlFile() = default;

std::vector<double> OpenCvXmlFile::numbers(const char* key, std::size_t count) const {
  const XMLElement* node = parsed_->root->FirstChildElement(key);
  if (node == nullptr) throw DataFileError(path_, lineOf(*parsed_->root), nodeProblem(key, "missing"));
  if (const XMLElement* again = node->NextSiblingElement(key))
    throw DataFileError(path_, lineOf(*again),
                        nodeProblem(key, "given twice (first at line " + std::to_string(lineOf(*node)) + ")"));
  const char* type = node->Attribute("type_id");
  std::vector<double> values;
  if (type == nullptr) values = listNumbers(*node, key, path_);
  else if (std::string_view(type) == "opencv-matrix") values = matrixNumbers(*node, key, path_);
  else
    throw DataFileError(path_, lineOf(*node),
                        nodeProblem(key, "type_id '" + std::string(type) + "' is not read (only opencv-matrix)"));
  if (values.size() != count) {
    std::ostringstream problem;
    problem << "expected " << count << " numbers, found " << values.size();
    throw DataFileError(path_, lineOf(*node), nodeProblem(key, problem.str()));
  }
  return values;
}

}  // namespace intent::data
