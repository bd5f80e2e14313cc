#pragma once
// A folder of numbered video frames, MOTChallenge style: img1/000001.jpg, 000002.jpg, ...
// (the number is the frame, from 1). Frames missing from the numbering are gaps the caller sees
// as such (a source repository lost a file; the video went on), not errors. A file that is
// there but does not decode is an error naming it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace intent::data {

class FrameFolder {
 public:
  // Lists `dir`: every file whose name is digits followed by `extension` (".jpg") is a frame;
  // other files are ignored. Throws DataFileError when the folder does not exist or holds no
  // frame, or when two files claim the same number (000007.jpg and 7.jpg).
  explicit FrameFolder(const std::string& dir, const std::string& extension = ".jpg");

  std::int64_t first() const { return first_; }
  std::int64_t last() const { return first_ + static_cast<std::int64_t>(paths_.size()) - 1; }
  bool has(std::int64_t frame) const;
  // Frame numbers between first() and last() with no file.
  std::vector<std::int64_t> gaps() const;
  // The file of a frame; empty for a gap or a frame outside first()..last().
  std::string path(std::int64_t frame) const;

  // The frame's image as 8-bit BGR; nullopt for a gap or a frame outside first()..last().
  // Throws DataFileError naming the file when it does not decode.
  std::optional<cv::Mat> read(std::int64_t frame) const;

 private:
  std::int64_t first_ = 0;
  std::vector<std::string> paths_;  // index frame - first_; empty string for a gap
};

}  // namespace intent::data
