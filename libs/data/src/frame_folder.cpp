#include "intent/data/frame_folder.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <map>

#include <opencv2/imgcodecs.hpp>

#include "intent/data/data_file_error.h"

namespace intent::data {

namespace {

// The frame number of a file name "<digits><extension>"; nullopt for any other name.
std::optional<std::int64_t> frameNumber(const std::string& name, const std::string& extension) {
  if (name.size() <= extension.size() || name.compare(name.size() - extension.size(), extension.size(), extension) != 0)
    return std::nullopt;
  const std::string stem = name.substr(0, name.size() - extension.size());
  if (!std::all_of(stem.begin(), stem.end(), [](unsigned char c) { return std::isdigit(c) != 0; })) return std::nullopt;
  std::int64_t n = 0;
  const auto [end, error] = std::from_chars(stem.data(), stem.data() + stem.size(), n);
  if (error != std::errc{} || end != stem.data() + stem.size()) return std::nullopt;
  return n;
}

}  // namespace

FrameFolder::FrameFolder(const std::string& dir, const std::string& extension) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw DataFileError(dir, 0, "not a folder of frames");
  std::map<std::int64_t, std::string> found;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file()) continue;
    const auto n = frameNumber(entry.path().filename().string(), extension);
    if (!n) continue;
    const auto [it, inserted] = found.emplace(*n, entry.path().string());
    if (!inserted)
      throw DataFileError(entry.path().string(), 0, "frame " + std::to_string(*n) + " is also " + it->second);
  }
  if (ec) throw DataFileError(dir, 0, "cannot list: " + ec.message());
  if (found.empty()) throw DataFileError(dir, 0, "no frames named <number>" + extension);
  first_ = found.begin()->first;
  paths_.resize(static_cast<std::size_t>(found.rbegin()->first - first_ + 1));
  for (auto& [n, p] : found) paths_[static_cast<std::size_t>(n - first_)] = std::move(p);
}

bool FrameFolder::has(std::int64_t frame) const { return !path(frame).empty(); }

std::string FrameFolder::path(std::int64_t frame) const {
  if (frame < first_ || frame > last()) return {};
  return paths_[static_cast<std::size_t>(frame - first_)];
}

std::vector<std::int64_t> FrameFolder::gaps() const {
  std::vector<std::int64_t> out;
  for (std::size_t i = 0; i < paths_.size(); ++i)
    if (paths_[i].empty()) out.push_back(first_ + static_cast<std::int64_t>(i));
  return out;
}

std::optional<cv::Mat> FrameFolder::read(std::int64_t frame) const {
  const std::string file = path(frame);
  if (file.empty()) return std::nullopt;
  cv::Mat image;
  try {
    image = cv::imread(file, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw DataFileError(file, 0, std::string("cannot decode the image: ") + e.what());
  }
  if (image.empty()) throw DataFileError(file, 0, "cannot read or decode the image");
  return image;
}

}  // namespace intent::data
