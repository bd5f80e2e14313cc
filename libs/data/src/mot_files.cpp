#include "intent/data/mot_files.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "intent/data/data_file_error.h"
#include "intent/data/parse_number.h"

namespace intent::data {

std::vector<MotRow> readMot3d(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DataFileError(path, 0, "cannot open");
  std::vector<MotRow> rows;
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::vector<std::string> f;
    std::istringstream s(line);
    for (std::string field; std::getline(s, field, ',');) f.push_back(field);
    if (f.size() != 10)
      throw DataFileError(path, n,
                          "expected 10 columns frame,id,bb_left,bb_top,bb_width,bb_height,conf,x,y,z, found " +
                              std::to_string(f.size()));
    MotRow r{parseInteger(f[0], path, n, "frame"),
             parseInteger(f[1], path, n, "id"),
             parseFiniteNumber(f[2], path, n, "bb_left"),
             parseFiniteNumber(f[3], path, n, "bb_top"),
             parseFiniteNumber(f[4], path, n, "bb_width"),
             parseFiniteNumber(f[5], path, n, "bb_height"),
             parseFiniteNumber(f[6], path, n, "conf"),
             parseFiniteNumber(f[7], path, n, "x"),
             parseFiniteNumber(f[8], path, n, "y"),
             parseFiniteNumber(f[9], path, n, "z"),
             n};
    if (r.frame < 1) throw DataFileError(path, n, "frame numbers start at 1 (MOTChallenge), got " + f[0]);
    if (r.frame > kMaxMotFrame)
      throw DataFileError(
          path, n, "frame " + f[0] + " is beyond " + std::to_string(kMaxMotFrame) + ", the most a sequence may have");
    rows.push_back(r);
  }
  if (rows.empty()) throw DataFileError(path, 0, "no rows");
  return rows;
}

std::vector<metrics::Frame> alignFrames(const std::vector<MotRow>& truth, const std::string& truth_path,
                                        const std::vector<MotRow>& hypotheses, const std::string& hyp_path) {
  std::int64_t first = truth.front().frame, last = truth.front().frame;
  for (const MotRow& r : truth) {
    first = std::min(first, r.frame);
    last = std::max(last, r.frame);
  }
  for (const MotRow& r : hypotheses)
    if (r.frame < first || r.frame > last)
      throw DataFileError(hyp_path, r.line,
                          "frame " + std::to_string(r.frame) + " is not in the ground truth (" + std::to_string(first) +
                              ".." + std::to_string(last) + ", " + truth_path + ")");
  for (const auto* set : {&truth, &hypotheses}) {
    std::map<std::pair<std::int64_t, std::int64_t>, std::size_t> seen;
    for (const MotRow& r : *set) {
      if (r.id < 0) continue;  // detections carry id -1
      const auto [it, fresh] = seen.emplace(std::make_pair(r.frame, r.id), r.line);
      if (!fresh)
        throw DataFileError(set == &truth ? truth_path : hyp_path, r.line,
                            "id " + std::to_string(r.id) + " appears twice in frame " + std::to_string(r.frame) +
                                " (first on line " + std::to_string(it->second) + ")");
    }
  }
  std::vector<metrics::Frame> frames(static_cast<std::size_t>(last - first + 1));
  for (std::size_t i = 0; i < frames.size(); ++i) frames[i].number = first + static_cast<std::int64_t>(i);
  for (const MotRow& r : truth) frames[static_cast<std::size_t>(r.frame - first)].truth.push_back({r.id, {r.x, r.y}});
  for (const MotRow& r : hypotheses)
    frames[static_cast<std::size_t>(r.frame - first)].hypotheses.push_back({r.id, {r.x, r.y}});
  return frames;
}

}  // namespace intent::data
