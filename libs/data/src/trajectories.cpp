#include "intent/data/trajectories.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include "intent/data/data_file_error.h"
#include "intent/data/parse_number.h"

namespace intent::data {

namespace {

std::ifstream openOrThrow(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DataFileError(path, 0, "cannot open");
  return in;
}

// Splits on commas or whitespace; empty fields are kept for commas.
std::vector<std::string> fields(const std::string& line, char separator) {
  std::vector<std::string> out;
  if (separator == ',') {
    std::string field;
    std::istringstream s(line);
    while (std::getline(s, field, ',')) out.push_back(field);
    if (!line.empty() && line.back() == ',') out.emplace_back();
  } else {
    std::istringstream s(line);
    std::string field;
    while (s >> field) out.push_back(field);
  }
  for (std::string& f : out) {
    const auto b = f.find_first_not_of(" \t\r");
    const auto e = f.find_last_not_of(" \t\r");
    f = b == std::string::npos ? std::string() : f.substr(b, e - b + 1);
  }
  return out;
}

std::uint64_t identifier(double value, const std::string& path, std::size_t line) {
  if (value < 0.0 || value != std::floor(value) || value > 9.0e15)
    throw DataFileError(path, line, "id must be a non-negative integer, got " + std::to_string(value));
  return static_cast<std::uint64_t>(value);
}

bool isBlank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

bool looksLikeHeader(const std::vector<std::string>& f) {
  double v;
  return !f.empty() && std::from_chars(f[0].data(), f[0].data() + f[0].size(), v).ec != std::errc();
}

void sortAndCheck(TrajectorySet& set) {
  std::sort(set.samples.begin(), set.samples.end(),
            [](const auto& a, const auto& b) { return a.t_s < b.t_s || (a.t_s == b.t_s && a.id < b.id); });
  for (std::size_t i = 1; i < set.samples.size(); ++i)
    if (set.samples[i].t_s == set.samples[i - 1].t_s && set.samples[i].id == set.samples[i - 1].id)
      throw DataFileError(set.source, 0,
                          "id " + std::to_string(set.samples[i].id) +
                              " appears twice at t = " + std::to_string(set.samples[i].t_s) + " s");
  if (set.samples.empty()) throw DataFileError(set.source, 0, "no samples");
}

}  // namespace

TrajectorySet readObsmat(const std::string& path, double seconds_per_frame) {
  std::ifstream in = openOrThrow(path);
  TrajectorySet set{path, {}};
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (isBlank(line)) continue;
    const auto f = fields(line, ' ');
    if (f.size() != 8) throw DataFileError(path, n, "expected 8 columns, found " + std::to_string(f.size()));
    const double frame = parseFiniteNumber(f[0], path, n, "frame");
    const std::uint64_t id = identifier(parseFiniteNumber(f[1], path, n, "id"), path, n);
    set.samples.push_back({frame * seconds_per_frame,
                           id,
                           {parseFiniteNumber(f[2], path, n, "x"), parseFiniteNumber(f[4], path, n, "y")}});
  }
  sortAndCheck(set);
  return set;
}

TrajectorySet readSganText(const std::string& path, double seconds_per_frame) {
  std::ifstream in = openOrThrow(path);
  TrajectorySet set{path, {}};
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (isBlank(line)) continue;
    const auto f = fields(line, ' ');
    if (f.size() != 4)
      throw DataFileError(path, n, "expected 4 columns frame id x y, found " + std::to_string(f.size()));
    set.samples.push_back({parseFiniteNumber(f[0], path, n, "frame") * seconds_per_frame,
                           identifier(parseFiniteNumber(f[1], path, n, "id"), path, n),
                           {parseFiniteNumber(f[2], path, n, "x"), parseFiniteNumber(f[3], path, n, "y")}});
  }
  sortAndCheck(set);
  return set;
}

TrajectorySet readTrajectoriesCsv(const std::string& path, bool dedupe) {
  std::ifstream in = openOrThrow(path);
  TrajectorySet set{path, {}};
  std::vector<std::pair<TrajectorySample, std::size_t>> rows;  // with their line numbers
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (isBlank(line)) continue;
    const auto f = fields(line, ',');
    if (n == 1 && looksLikeHeader(f)) continue;
    if (f.size() != 4) throw DataFileError(path, n, "expected 4 columns t,id,x,y, found " + std::to_string(f.size()));
    rows.push_back({{parseFiniteNumber(f[0], path, n, "t"),
                     identifier(parseFiniteNumber(f[1], path, n, "id"), path, n),
                     {parseFiniteNumber(f[2], path, n, "x"), parseFiniteNumber(f[3], path, n, "y")}},
                    n});
  }
  // Sorted by (t, id, line): the first row of a repeated (id, t) comes first.
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
    if (a.first.t_s != b.first.t_s) return a.first.t_s < b.first.t_s;
    if (a.first.id != b.first.id) return a.first.id < b.first.id;
    return a.second < b.second;
  });
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i > 0 && rows[i].first.t_s == rows[i - 1].first.t_s && rows[i].first.id == rows[i - 1].first.id) {
      if (!dedupe)
        throw DataFileError(path, rows[i].second,
                            "id " + std::to_string(rows[i].first.id) +
                                " appears twice at t = " + std::to_string(rows[i].first.t_s) + " s (first on line " +
                                std::to_string(rows[i - 1].second) + "; --dedupe keeps the first)");
      ++set.duplicates_dropped;
      continue;
    }
    set.samples.push_back(rows[i].first);
  }
  sortAndCheck(set);
  return set;
}

std::vector<inference::Goal> readDestinations(const std::string& path, double radius_m) {
  std::ifstream in = openOrThrow(path);
  std::vector<inference::Goal> goals;
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (isBlank(line)) continue;
    const auto f = fields(line, ' ');
    if (f.size() != 2) throw DataFileError(path, n, "expected 2 columns x y, found " + std::to_string(f.size()));
    const int id = static_cast<int>(goals.size());
    goals.push_back({id,
                     "destination " + std::to_string(id),
                     {parseFiniteNumber(f[0], path, n, "x"), parseFiniteNumber(f[1], path, n, "y")},
                     radius_m});
  }
  if (goals.empty()) throw DataFileError(path, 0, "no destinations");
  return goals;
}

std::vector<inference::Goal> readGoalsCsv(const std::string& path) {
  std::ifstream in = openOrThrow(path);
  std::vector<inference::Goal> goals;
  std::set<int> ids;
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (isBlank(line)) continue;
    const auto f = fields(line, ',');
    if (n == 1 && looksLikeHeader(f)) continue;
    if (f.size() != 4)
      throw DataFileError(path, n, "expected 4 columns id,x,y,radius, found " + std::to_string(f.size()));
    const double id = parseFiniteNumber(f[0], path, n, "id");
    if (id != std::floor(id) || std::abs(id) > 1e9) throw DataFileError(path, n, "id must be an integer");
    if (!ids.insert(static_cast<int>(id)).second) throw DataFileError(path, n, "duplicate goal id " + f[0]);
    const double radius = parseFiniteNumber(f[3], path, n, "radius");
    if (!(radius > 0.0)) throw DataFileError(path, n, "radius must be > 0, got " + f[3]);
    goals.push_back({static_cast<int>(id),
                     "goal " + f[0],
                     {parseFiniteNumber(f[1], path, n, "x"), parseFiniteNumber(f[2], path, n, "y")},
                     radius});
  }
  if (goals.empty()) throw DataFileError(path, 0, "no goals");
  return goals;
}

}  // namespace intent::data
