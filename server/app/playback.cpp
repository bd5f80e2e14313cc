#include "app/playback.h"

#include <cstdio>

namespace intent::server {

Playback::Playback(PlaybackOptions options, observability::Log& log)
    : options_(std::move(options)), log_(log), recording_(recording::loadRecording(options_.file)) {
  log_.info("replaying " + options_.file + ": " + std::to_string(recording_.ticks.size()) + " ticks" +
            (recording_.truncated ? " (the file has no summary: cut short, read up to its last whole chunk)" : "") +
            (options_.reprocess ? ", reprocessing the recorded inputs" : ""));
}

SiteConfig Playback::site() const {
  SiteConfig site = parseSite(recording_.site_document);
  if (options_.reprocess) {
    // Calibrations give fusion each camera's field of view; the recorded detections are used
    // instead of the files' own. A site without data files here still reprocesses.
    try {
      loadSiteData(site, options_.data_dir);
    } catch (const std::exception& e) {
      log_.warn(std::string("site data not loaded (") + e.what() + "): cameras without calibration");
    }
  }
  return site;
}

RunnerOptions Playback::runnerOptions(std::function<void()> finished) {
  RunnerOptions r;
  r.speed = options_.speed;
  const auto begin = [this] {
    if (!started_) started_ = std::chrono::steady_clock::now();
  };
  if (options_.reprocess) {
    r.step = [this, begin](Pipeline& p) -> std::optional<SnapshotPtr> {
      begin();
      if (next_ >= recording_.ticks.size()) return std::nullopt;
      return p.tick(recording_.ticks[next_++].inputs);
    };
  } else {
    r.step = [this, begin](Pipeline& p) -> std::optional<SnapshotPtr> {
      begin();
      if (!replay_) replay_ = std::make_unique<recording::SnapshotReplay>(recording_, p.site().params.history_length);
      return replay_->next();
    };
  }
  // Paced by the recorded stamps: arrival ticks fall between clock ticks.
  r.next_stamp = [this]() -> std::optional<double> {
    const std::size_t i = options_.reprocess ? next_ : (replay_ ? replay_->position() : 0);
    if (i >= recording_.ticks.size()) return std::nullopt;
    return recording_.ticks[i].inputs.stamp_s;
  };
  r.finished = [this, finished = std::move(finished)] {
    const double wall =
        started_ ? std::chrono::duration<double>(std::chrono::steady_clock::now() - *started_).count() : 0.0;
    const double site_s = recording_.ticks.empty() ? 0.0 : recording_.ticks.back().inputs.stamp_s;
    char line[200];
    std::snprintf(line, sizeof line, "replay finished: %zu ticks, %.1f s of site time in %.3f s (%.0fx real time)",
                  recording_.ticks.size(), site_s, wall, wall > 0.0 ? site_s / wall : 0.0);
    log_.info(line);
    if (finished) finished();
  };
  return r;
}

}  // namespace intent::server
