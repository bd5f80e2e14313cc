// The data-file readers, one target each (INTENT_FUZZ_READER picks it at compile time): goals
// JSON and CSV, trajectories CSV, MOTChallenge and keypoint detection files (through PETS view
// 1's camera), the Tsai XML and pinhole JSON calibrations, ETH/UCY obsmat, mot3d ground truth.
// DataFileError (file and line) is the expected refusal.
#include "../core/vision/pets_view1_camera.h"
#include "fuzz_input.h"
#include "intent/data/calibration.h"
#include "intent/data/data_file_error.h"
#include "intent/data/detections.h"
#include "intent/data/mot_files.h"
#include "intent/data/trajectories.h"

namespace {

using namespace intent;

void read(const std::string& path) {
#if INTENT_FUZZ_READER == 1
  data::readGoalsJson(path);
#elif INTENT_FUZZ_READER == 2
  data::readGoalsCsv(path);
#elif INTENT_FUZZ_READER == 3
  data::readTrajectoriesCsv(path);
#elif INTENT_FUZZ_READER == 4
  data::readMotDetections(path, vision::testing::petsView1Camera(), {});
#elif INTENT_FUZZ_READER == 5
  data::readKeypointDetections(path, vision::testing::petsView1Camera(), {});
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
  intent::fuzz::MemoryInput file("reader");
  try {
    read(file.write(intent::fuzz::text(data, size)));
  } catch (const intent::data::DataFileError&) {}
  return 0;
}
