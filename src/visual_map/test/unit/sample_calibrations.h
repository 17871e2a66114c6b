#ifndef VISUAL_MAP_TEST_UNIT_SAMPLE_CALIBRATIONS_H
#define VISUAL_MAP_TEST_UNIT_SAMPLE_CALIBRATIONS_H

#include <Eigen/Core>

#include "ardrone_common/angles.h"
#include "ardrone_common/testing/sample_calibrations.h"
#include "visual_map/camera_model.h"

namespace visual_map
{
namespace test
{
inline double deg(double d)
{
  return ardrone_common::degToRad(d);
}

// A sample calibration of ardrone_common's test helpers as visual_map's intrinsics.
inline CameraIntrinsics toIntrinsics(const ardrone_common::testing::SampleCalibration& c)
{
  CameraIntrinsics in;
  in.fx = c.fx;
  in.fy = c.fy;
  in.cx = c.cx;
  in.cy = c.cy;
  in.distortion = c.distortion;
  in.width_px = c.width_px;
  in.height_px = c.height_px;
  return in;
}

// AR.Drone 2 sample bottom calibration at 640x360 (ardrone_autonomy data/camera_info/ardrone_bottom.yaml).
inline CameraIntrinsics bottomCalibration()
{
  return toIntrinsics(ardrone_common::testing::ardrone2Bottom());
}

// AR.Drone 2 sample front calibration at 640x360: strong barrel distortion.
inline CameraIntrinsics frontCalibration()
{
  return toIntrinsics(ardrone_common::testing::ardrone2Front());
}

}  // namespace test
}  // namespace visual_map

#endif  // VISUAL_MAP_TEST_UNIT_SAMPLE_CALIBRATIONS_H
