#pragma once
// Camera calibration files: the PETS 2009 Tsai XML and OpenCV pinhole JSON (mot3d's
// calibration.json). Errors name the file and what is missing or wrong.

#include <memory>
#include <string>

#include "vision/pinhole_camera.h"
#include "vision/tsai_camera.h"

namespace intent::data {

// <Camera name><Geometry width height dpx dpy .../><Intrinsic focal kappa1 cx cy sx/>
// <Extrinsic tx ty tz rx ry rz/></Camera>, millimetres and radians.
vision::TsaiCalibration readTsaiCalibration(const std::string& path, std::string* name = nullptr);
std::unique_ptr<vision::TsaiCamera> readTsaiCamera(const std::string& path);

// {"View_001": {"K": 3x3, "dist": [k1,k2,p1,p2,k3], "R": 3x3, "t": [3]}, ...}, world in mm. The
// file has no image size: the caller gives it.
vision::PinholeCalibration readPinholeCalibration(const std::string& path, const std::string& view, int width,
                                                  int height);

}  // namespace intent::data
