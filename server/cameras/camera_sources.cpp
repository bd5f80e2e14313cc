// The three sources read on the clock (cameras/camera_source.h) and the one place that picks a
// camera's source by its kind.

#include <memory>
#include <string>
#include <utility>

#include "cameras/camera_source.h"
#include "cameras/frame_schedule.h"
#include "sim/simulated_camera.h"

namespace intent::server {

namespace {

sim::SimulatedCameraParams withSeed(sim::SimulatedCameraParams p, std::uint64_t seed) {
  p.seed = seed;
  return p;
}

class SimulatedSource final : public CameraSource {
 public:
  SimulatedSource(const SimulatedCameraConfig& config, std::uint64_t seed)
      : camera_(withSeed(config.params, seed)), schedule_(config.rate_hz) {}

  std::optional<SourceFrame> read(double stamp_s, std::span<const Vec2> people_m) override {
    if (!schedule_.due(stamp_s)) return std::nullopt;
    // It looks at the world as it is now: its stamp is site time.
    return SourceFrame{camera_.observe(people_m), stamp_s, std::nullopt};
  }
  double rateHz() const override { return schedule_.rateHz(); }

 private:
  sim::SimulatedCamera camera_;
  FrameSchedule schedule_;
};

class ReplaySource final : public CameraSource {
 public:
  // The frames are the site's (which outlives the pipeline's sources), at least one.
  explicit ReplaySource(const ReplayCameraConfig& config) : frames_(config.frames), schedule_(config.rate_hz) {}

  std::optional<SourceFrame> read(double stamp_s, std::span<const Vec2>) override {
    const auto k = schedule_.due(stamp_s);
    if (!k) return std::nullopt;
    const auto& f = frames_[*k % frames_.size()];  // the recording loops
    return SourceFrame{f.detections, f.stamp_s, std::nullopt};
  }
  double rateHz() const override { return schedule_.rateHz(); }

 private:
  const std::vector<tracking::DetectionFrame>& frames_;
  FrameSchedule schedule_;
};

// Decoding and detection run in read(): about 6 ms a frame on a quiet machine (docs/server.md).
class FramesSource final : public CameraSource {
 public:
  FramesSource(const FramesCameraConfig& config, std::shared_ptr<const vision::Camera> model, std::size_t index)
      : camera_(config.listing, std::move(model), static_cast<int>(index)),
        schedule_(config.rate_hz),
        record_every_(static_cast<std::uint64_t>(config.record_every)),
        index_(index) {}

  std::optional<SourceFrame> read(double stamp_s, std::span<const Vec2>) override {
    const auto k = schedule_.due(stamp_s);
    if (!k) return std::nullopt;
    auto image = camera_.detect(static_cast<std::size_t>(*k % camera_.frames()));  // looped, as a replay
    if (!image) return std::nullopt;  // a gap in the numbering: the camera gives no frame
    SourceFrame out;
    out.detections = std::move(image->detections);
    out.source_stamp_s = static_cast<double>(image->number - camera_.first()) / schedule_.rateHz();
    if (read_++ % record_every_ == 0)
      out.image =
          CameraImage{index_, stamp_s, image->number, std::make_shared<const std::string>(std::move(image->jpeg))};
    return out;
  }
  double rateHz() const override { return schedule_.rateHz(); }

 private:
  FramesCamera camera_;
  FrameSchedule schedule_;
  std::uint64_t record_every_;
  std::size_t index_;
  std::uint64_t read_ = 0;  // frames given (gaps not counted), for record_every
};

}  // namespace

std::unique_ptr<CameraSource> makeCameraSource(const CameraConfig& camera, std::size_t index, std::uint64_t& seed) {
  // One overload per kind: a new kind does not compile until it says what it reads.
  struct Make {
    const CameraConfig& camera;
    std::size_t index;
    std::uint64_t& seed;
    std::unique_ptr<CameraSource> operator()(const SimulatedCameraConfig& s) const {
      return std::make_unique<SimulatedSource>(s, ++seed);
    }
    std::unique_ptr<CameraSource> operator()(const ReplayCameraConfig& r) const {
      return r.frames.empty() ? nullptr : std::make_unique<ReplaySource>(r);
    }
    std::unique_ptr<CameraSource> operator()(const FramesCameraConfig& f) const {
      return f.listing && camera.model ? std::make_unique<FramesSource>(f, camera.model, index) : nullptr;
    }
    std::unique_ptr<CameraSource> operator()(const ExternalCameraConfig&) const {
      return nullptr;
    }                                                                                           // POST /v1/detections
    std::unique_ptr<CameraSource> operator()(const DdsCameraConfig&) const { return nullptr; }  // the node's beliefs
  };
  return std::visit(Make{camera, index, seed}, camera.source);
}

}  // namespace intent::server
