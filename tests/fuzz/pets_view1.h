#pragma once
// PETS 2009 view 1's Tsai camera (calibration_tsai/View_001.xml's numbers), for the targets
// that need a real camera model without reading the data set: the detection readers, and the
// API's image boxes on an external camera.

#include "vision/tsai_camera.h"

namespace intent::fuzz {

inline vision::TsaiCamera petsView1() {
  vision::TsaiCalibration c;
  c.width = 768, c.height = 576;
  c.dpx_mm = 5.1273271277e-03, c.dpy_mm = 4.65e-03;
  c.focal_mm = 5.5549183034, c.kappa1_per_mm2 = 5.1113043639e-03;
  c.cx_px = 324.22149053, c.cy_px = 282.56650051, c.sx = 1.0937855397;
  c.tx_mm = 828.73214225, c.ty_mm = -3175.4796051, c.tz_mm = 35469.298547;
  c.rx_rad = 2.0405458695, c.ry_rad = -0.89337703748, c.rz_rad = -0.43056124791;
  return vision::TsaiCamera("View_001", c);
}

}  // namespace intent::fuzz
