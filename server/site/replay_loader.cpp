#include <filesystem>

#include "intent/data/calibration.h"
#include "intent/data/detections.h"
#include "intent/data/frame_folder.h"
#include "site/site_config.h"

namespace intent::server {

namespace {

// What a camera of each kind reads from --data beyond its calibration.
struct CameraData {
  const std::filesystem::path& root;
  std::size_t index;
  const std::shared_ptr<const vision::Camera>& model;

  void operator()(ReplayCameraConfig& r) const {
    data::DetectionSourceParams params;
    params.camera = static_cast<int>(index);
    params.min_score = r.min_score;
    params.seconds_per_frame = 1.0 / r.rate_hz;
    const std::string path = (root / r.detections).string();
    r.frames = r.format == "motchallenge" ? data::readMotDetections(path, *model, params)
                                          : data::readKeypointDetections(path, *model, params);
  }
  // Listed now so that a missing or empty folder is refused at start, naming it; the frames
  // themselves are decoded one at a time as site time reaches them.
  void operator()(FramesCameraConfig& f) const {
    f.listing = std::make_shared<const data::FrameFolder>((root / f.folder).string());
    f.tsai = data::readTsaiCalibration((root / f.calibration).string());
  }
  void operator()(SimulatedCameraConfig&) const {}
  void operator()(ExternalCameraConfig&) const {}
  void operator()(DdsCameraConfig&) const {}
};

}  // namespace

void loadSiteData(SiteConfig& site, const std::string& data_dir) {
  const std::filesystem::path root(data_dir);
  loadSiteInferenceParams(site.inference, site.document, data_dir, site.goals);
  for (std::size_t i = 0; i < site.cameras.size(); ++i) {
    CameraConfig& c = site.cameras[i];
    if (const std::string calibration = cameraCalibration(c); !calibration.empty())
      c.model = data::readTsaiCamera((root / calibration).string());
    std::visit(CameraData{root, i, c.model}, c.source);
  }
}

}  // namespace intent::server
