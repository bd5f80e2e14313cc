// The data-file readers, one target each (INTENT_FUZZ_READER picks it at compile time): goals
// JSON and CSV, trajectories CSV, MOTChallenge and keypoint detection files (through PETS view
// 1's camera), the Tsai XML and pinhole JSON calibrations, ETH/UCY obsmat, mot3d ground truth.
// DataFileError (file and line) is the expected refusal.
#include "fuzz_input.h"
#include "intent/data/calibration.h"
#include "intent/data/data_file_error.h"
#include "intent/data/detections.h"
#include "intent/data/mot_files.h"
#include "intent/data/trajectories.h"
#include "vision/tsai_camera.h"

namespace {

using namespace intent;

vision::TsaiCamera petsView1() {  // calibration_tsai/View_001.xml's numbers
  vision::TsaiCalibration c;
  c.width = 768, c.height = 576;
  c.dpx_mm = 5.1273271277e-03, c.dpy_mm = 4.65e-03;
  c.focal_mm = 5.5549183034, c.kappa1_per_mm2 = 5.1113043639e-03;
  c.cx_px = 324.22149053, c.cy_px = 282.56650051, c.sx = 1.0937855397;
  c.tx_mm = 828.73214225, c.ty_mm = -3175.4796051, c.tz_mm = 35469.298547;
  c.rx_rad = 2.0405458695, c.ry_rad = -0.89337703748, c.rz_rad = -0.43056124791;
  return vision::TsaiCamera("View_001", c);
}

void read(const std::string& path) {
#if INTENT_FUZZ_READER == 1
  data::readGoalsJson(path);
#elif INTENT_FUZZ_READER == 2
  data::readGoalsCsv(path);
#elif INTENT_FUZZ_READER == 3
  data::readTrajectoriesCsv(path);
#elif INTENT_FUZZ_READER == 4
  data::readMotDetections(path, petsView1(), {});
#elif INTENT_FUZZ_READER == 5
  data::readKeypointDetections(path, petsView1(), {});
#elif INTENT_FUZZ_READER == 6
  data::readTsaiCamera(path);
#elif INTENT_FUZZ_READER == 7
  data::readPinholeCalibration(path, "View_001", 1920, 1080);
#elif INTENT_FUZZ_READER == 8
  data::readObsmat(path, 0.4);
#elif INTENT_FUZZ_READER == 9
  data::readMot3d(path);
#else
#error "INTENT_FUZZ_READER: 1..9"
#endif
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  intent::fuzz::InputFile file("reader" + std::to_string(INTENT_FUZZ_READER));
  try {
    read(file.write(intent::fuzz::text(data, size)));
  } catch (const intent::data::DataFileError&) {
  }
  return 0;
}
