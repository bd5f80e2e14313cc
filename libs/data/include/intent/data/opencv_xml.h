#pragma once
// The numbers in an OpenCV FileStorage XML file (<opencv_storage>), read with tinyxml2 instead
// of cv::FileStorage: fuzzing found OpenCV 4.6's own XML parser dereferencing NULL on a broken
// file (tests/fuzz/findings/wildtrack_calibration-opencv-filestorage-segv), and calibration
// files come from wherever a site got them. Only what calibration files use is read: a
// top-level node holding a plain list of numbers, or an opencv-matrix (rows, cols, dt d or f,
// data). Every refusal is a DataFileError naming the file and the line.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace intent::data {

class OpenCvXmlFile {
 public:
  // Reads and parses the whole file (at most kMaxBytes) and checks its root is <opencv_storage>.
  explicit OpenCvXmlFile(const std::string& path);
  ~OpenCvXmlFile();
  OpenCvXmlFile(const OpenCvXmlFile&) = delete;
  OpenCvXmlFile& operator=(const OpenCvXmlFile&) = delete;

  // The top-level node `key`'s numbers in row-major order: exactly `count` of them, all finite.
  // A dt "f" matrix's values are rounded to float first, as cv::FileStorage stored them.
  std::vector<double> numbers(const char* key, std::size_t count) const;

  static constexpr std::size_t kMaxBytes = 1 << 20;  // a calibration file is a few hundred bytes

 private:
  struct Parsed;
  std::string path_;
  std::unique_ptr<Parsed> parsed_;
};

}  // namespace intent::data
