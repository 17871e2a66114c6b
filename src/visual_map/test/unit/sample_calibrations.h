#ifndef VISUAL_MAP_TEST_UNIT_SAMPLE_CALIBRATIONS_H
#define VISUAL_MAP_TEST_UNIT_SAMPLE_CALIBRATIONS_H

#include <Eigen/Core>

#include "visual_map/camera_model.h"

namespace visual_map
{
namespace test
{
inline double deg(double d)
{
  return d * EIGEN_PI / 180.0;
}

// AR.Drone 2 sample bottom calibration at 640x360 (ardrone_autonomy data/camera_info/ardrone_bottom.yaml).
inline CameraIntrinsics bottomCalibration()
{
  CameraIntrinsics in;
  in.fx = 700.5;
  in.fy = 701.7;
  in.cx = 319.5;
  in.cy = 218.7;
  in.distortion = {{0.018, 0.052, 0.0, 0.0, 0.0}};
  in.width_px = 640;
  in.height_px = 360;
  return in;
}

// AR.Drone 2 sample front calibration at 640x360: strong barrel distortion.
inline CameraIntrinsics frontCalibration()
{
  CameraIntrinsics in;
  in.fx = 569.9;
  in.fy = 568.0;
  in.cx = 331.4;
  in.cy = 135.9;
  in.distortion = {{-0.527, 0.274, 0.021, -0.0064, 0.0}};
  in.width_px = 640;
  in.height_px = 360;
  return in;
}

}  // namespace test
}  // namespace visual_map

#endif  // VISUAL_MAP_TEST_UNIT_SAMPLE_CALIBRATIONS_H
