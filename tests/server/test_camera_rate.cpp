// A camera's one rate (the site's rate_hz) drives how often it gives a frame, on a clock that
// does not change: the frames the pipeline takes from it, their stamps, and the rate
// GET /v1/cameras reports.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <vector>

#include "../test_data_dir.h"
#include "cameras/frame_schedule.h"
#include "pipeline/pipeline.h"
#include "site/site_config.h"

namespace intent::server {
namespace {

using nlohmann::json;

TEST(FrameSchedule, GivesFrameKOnceAtTheFirstLookAtOrAfterKOverTheRate) {
  FrameSchedule s(10.0);
  std::vector<std::uint64_t> given;
  for (int tick = 1; tick <= 30; ++tick)  // a 30 Hz clock for one second
    if (const auto k = s.due(tick / 30.0)) given.push_back(*k);
  EXPECT_EQ(given, (std::vector<std::uint64_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
  EXPECT_FALSE(s.due(1.0)) << "frame 10 was given";
  FrameSchedule same(30.0);  // as fast as the clock: every tick, none lost to rounding
  int frames = 0;
  for (int tick = 1; tick <= 300; ++tick) frames += same.due(tick / 30.0) ? 1 : 0;
  EXPECT_EQ(frames, 300);
}

// The demo lab's simulated cameras at the given rate on its 30 Hz clock: the frames camera 0
// gave over `ticks` clock ticks, and the rate the last snapshot reports for it.
struct Counted {
  int frames = 0;
  double reported_hz = 0.0;
  std::vector<double> stamps;  // site times of its frames
};
Counted countFrames(double rate_hz, int ticks) {
  json doc = demoSiteDocument();
  for (auto& c : doc["cameras"]) c["rate_hz"] = rate_hz;
  Pipeline p(parseSite(doc));
  Counted out;
  for (int t = 0; t < ticks; ++t) {
    const SnapshotPtr s = p.tick();
    if (p.lastInputs().cameras[0].has_frame) {
      ++out.frames;
      out.stamps.push_back(p.time());
    }
    if (s) out.reported_hz = s->cameras[0].rate_hz;
  }
  return out;
}

TEST(CameraRate, ASimulatedCamerasRateDrivesHowOftenItSees) {
  const Counted full = countFrames(30.0, 90);  // three seconds of site time
  const Counted third = countFrames(10.0, 90);
  const Counted slow = countFrames(2.5, 90);
  EXPECT_EQ(full.frames, 90);
  EXPECT_EQ(third.frames, 31);  // frames 0..30: 0 at the first tick, k at site time k / 10
  EXPECT_EQ(slow.frames, 8);    // frames 0..7
  EXPECT_NEAR(full.reported_hz, 30.0, 0.6);
  EXPECT_NEAR(third.reported_hz, 10.0, 0.6);
  EXPECT_NEAR(slow.reported_hz, 2.5, 0.6);
  // Frame 0 is due at once and fed at the first tick (1/30 s); frame k at the tick at k / 10 s.
  ASSERT_EQ(third.stamps.size(), 31u);
  for (std::size_t k = 1; k < third.stamps.size(); ++k) EXPECT_NEAR(third.stamps[k], 0.1 * k, 1e-9) << "frame " << k;
}

// PETS09-S2L1 view 1 said to be a 3.5 Hz recording, on the site's 7 Hz clock: a frame every
// other tick, the file's frames one after the other, stamped k / 3.5 s.
TEST(CameraRate, AReplayCamerasRateDrivesWhichFrameItGives) {
  const std::string data = test::dataDirWith("pets09_s2l1/calibration_tsai/View_001.xml");
  if (data.empty()) GTEST_SKIP() << "PETS09-S2L1 is not in " << test::dataDir();
  json doc = json::parse(std::ifstream(std::string(INTENT_SOURCE_DIR) + "/server/sites/pets09_s2l1.json"));
  doc["cameras"] = json::array({doc["cameras"][0]});
  doc["cameras"][0]["rate_hz"] = 3.5;
  SiteConfig site = parseSite(doc);
  loadSiteData(site, data);
  Pipeline p(std::move(site));
  std::vector<double> source_stamps;
  int frames = 0;
  for (int t = 0; t < 70; ++t) {  // ten seconds of site time
    p.tick();
    const CameraInput& in = p.lastInputs().cameras[0];
    if (!in.has_frame) continue;
    ++frames;
    source_stamps.push_back(*in.source_stamp_s);
  }
  EXPECT_EQ(frames, 36);  // frames 0..35: frame k at the tick at k / 3.5 s
  for (std::size_t i = 1; i < source_stamps.size(); ++i)
    EXPECT_NEAR(source_stamps[i] - source_stamps[i - 1], 1.0 / 3.5, 1e-9) << "the file's next frame, " << i;
}

}  // namespace
}  // namespace intent::server
