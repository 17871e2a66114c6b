#ifndef ARDRONE_COMMON_TESTING_SAMPLE_CALIBRATIONS_H
#define ARDRONE_COMMON_TESTING_SAMPLE_CALIBRATIONS_H

#include <array>

namespace ardrone_common
{
namespace testing
{
// A pinhole + plumb_bob calibration as camera_info writes it (pixels; distortion k1 k2 p1 p2 k3), without any
// package's camera type so that every package's tests can build theirs from it.
struct SampleCalibration
{
  int width_px;
  int height_px;
  double fx;
  double fy;
  double cx;
  double cy;
  std::array<double, 5> distortion;
};

// AR.Drone 2 bottom camera at 640x360 (ardrone_autonomy's sample data/camera_info/ardrone_bottom.yaml): mild
// distortion.
inline SampleCalibration ardrone2Bottom()
{
  return SampleCalibration{640, 360, 700.5, 701.7, 319.5, 218.7, {{0.018, 0.052, 0.0, 0.0, 0.0}}};
}

// AR.Drone 2 front camera at 640x360 (ardrone_autonomy's sample data/camera_info/ardrone_front.yaml): strong
// barrel distortion.
inline SampleCalibration ardrone2Front()
{
  return SampleCalibration{640, 360, 569.9, 568.0, 331.4, 135.9, {{-0.527, 0.274, 0.021, -0.0064, 0.0}}};
}

}  // namespace testing
}  // namespace ardrone_common

#endif  // ARDRONE_COMMON_TESTING_SAMPLE_CALIBRATIONS_H
