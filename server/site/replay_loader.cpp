#include <filesystem>

#include "intent/data/calibration.h"
#include "intent/data/detections.h"
#include "intent/data/frame_folder.h"
#include "site/site_config.h"

namespace intent::server {

void loadSiteData(SiteConfig& site, const std::string& data_dir) {
  const std::filesystem::path root(data_dir);
  loadSiteInferenceParams(site.inference, site.document, data_dir);
  for (std::size_t i = 0; i < site.cameras.size(); ++i) {
    CameraConfig& c = site.cameras[i];
    if (!c.calibration.empty()) c.model = data::readTsaiCamera((root / c.calibration).string());
    // Listed now so that a missing or empty folder is refused at start, naming it; the frames
    // themselves are decoded one at a time as site time reaches them.
    if (c.source == "frames") {
      c.frames.listing = std::make_shared<const data::FrameFolder>((root / c.frames.folder).string());
      c.frames.tsai = data::readTsaiCalibration((root / c.calibration).string());
    }
    ReplayConfig& r = c.replay;
    if (c.source != "replay") continue;
    std::shared_ptr<const vision::Camera> camera = data::readTsaiCamera((root / r.calibration).string());
    c.model = camera;
    data::DetectionSourceParams params;
    params.camera = static_cast<int>(i);
    params.min_score = r.min_score;
    params.seconds_per_frame = 1.0 / r.fps;
    const std::string path = (root / r.detections).string();
    r.frames = r.format == "motchallenge" ? data::readMotDetections(path, *camera, params)
                                          : data::readKeypointDetections(path, *camera, params);
  }
}

}  // namespace intent::server
