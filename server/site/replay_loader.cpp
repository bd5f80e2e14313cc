#include <filesystem>

#include "data/calibration.h"
#include "data/detections.h"
#include "site/site_config.h"

namespace intent::server {

void loadReplays(SiteConfig& site, const std::string& data_dir) {
  const std::filesystem::path root(data_dir);
  for (std::size_t i = 0; i < site.cameras.size(); ++i) {
    ReplayConfig& r = site.cameras[i].replay;
    if (site.cameras[i].source != "replay") continue;
    const auto camera = data::readTsaiCamera((root / r.calibration).string());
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
