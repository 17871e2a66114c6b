#ifndef ARDRONE_SIM_CAMERA_H
#define ARDRONE_SIM_CAMERA_H

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "ardrone_sim/motion_model.h"
#include "ardrone_sim/noise.h"
#include "ardrone_sim/random.h"
#include "ardrone_sim/renderer.h"
#include "visual_map/camera_model.h"

namespace ardrone_sim
{
enum class CameraId
{
  kFront = 0,
  kBottom = 1
};

const char* toString(CameraId id);

// How a simulated camera is set up. Zero width/height/hfov take the drone model's default:
// bottom 176x144 (AR.Drone 1) or 320x240 (AR.Drone 2) with the paper's 64 deg horizontal field
// of view; front 320x240 at 80.3 deg (AR.Drone 1, 93 deg diagonal lens) or 640x360 at 84.1 deg
// (AR.Drone 2, 92 deg diagonal). A calibration (has_calibration) replaces all three.
struct CameraSetup
{
  double fps = 15.0;
  int width_px = 0;
  int height_px = 0;
  double hfov_rad = 0.0;
  bool has_calibration = false;
  visual_map::CameraIntrinsics calibration;

  void validate(const std::string& name) const;
};

// The camera the simulator renders with for `id` on `drone_model` (1 or 2).
visual_map::PinholeCamera resolveCamera(CameraId id, int drone_model, const CameraSetup& setup);

// Reads a camera_calibration / camera_info_manager YAML (image_width, image_height,
// camera_matrix.data, distortion_model plumb_bob, distortion_coefficients.data). Throws
// std::runtime_error naming the file and the key.
visual_map::CameraIntrinsics loadCameraCalibration(const std::string& path);

// One delivered video frame. The image is CV_8UC3 in R, G, B order; capture_time_s is its stamp
// (the exposure centre), delivery_time_s when it arrives (capture + video latency).
struct CameraFrame
{
  CameraId camera = CameraId::kBottom;
  uint32_t frame_number = 0;
  double capture_time_s = 0.0;
  double delivery_time_s = 0.0;
  cv::Mat image_rgb;
};

// One camera of the drone: captures at its frame rate while active, renders the view at the
// true pose, applies motion blur, automatic white balance and pixel noise, drops frames and
// delays delivery by the video latency (NoiseParams), each from its own random stream.
class CameraSimulator
{
public:
  CameraSimulator(CameraId id, const visual_map::PinholeCamera& camera, const Eigen::Isometry3d& T_base_camera,
                  double fps, const NoiseParams& noise, uint64_t seed);

  // Called after every model step with the true state and the true base pose history (newest
  // last, one per step of step_s, for the motion blur); captures a frame when one is due and
  // the camera is active. The view is rendered at visual_map::cameraPoseInWorld of the state.
  void step(double time_s, double step_s, bool active, const DroneState& truth,
            const std::deque<Eigen::Isometry3d>& T_world_base_history, FloorRenderer* renderer);
  // Moves the frames whose delivery time has come (<= time_s) to `out`.
  void collect(double time_s, std::vector<CameraFrame>* out);

  // Post-processing of a rendered image: blur along `blur_px` (the image motion over the
  // exposure, px), white balance (frame interval dt_s) and noise.
  void applyEffects(const Eigen::Vector2d& blur_px, double dt_s, cv::Mat* image_rgb);

  const visual_map::PinholeCamera& camera() const
  {
    return camera_;
  }
  const Eigen::Isometry3d& mount() const
  {
    return T_base_camera_;
  }
  uint32_t frameNumber() const
  {
    return frame_number_;
  }
  double fps() const
  {
    return fps_;
  }
  // White-balance gains (R, G, B) currently applied.
  const cv::Vec3d& whiteBalanceGains() const
  {
    return gains_;
  }

private:
  Eigen::Vector2d blurVector(const Eigen::Isometry3d& T_world_camera, const Eigen::Isometry3d& T_world_camera_earlier,
                             double half_exposure_s, double earlier_dt_s) const;

  CameraId id_;
  visual_map::PinholeCamera camera_;
  Eigen::Isometry3d T_base_camera_;
  double fps_;
  NoiseParams noise_;
  Rng video_rng_;           // drops and latency jitter
  Rng image_rng_;           // noise-table offsets
  cv::Mat noise_positive_;  // 1 x N CV_8U: max(noise, 0); a frame reads N / 4 of it from an offset
  cv::Mat noise_negative_;  // max(-noise, 0)
  uint64_t next_frame_index_ = 0;
  uint32_t frame_number_ = 0;
  double last_capture_s_ = -1.0;
  double last_delivery_s_ = 0.0;
  bool gains_initialised_ = false;
  cv::Vec3d gains_{1.0, 1.0, 1.0};
  std::deque<CameraFrame> pending_;
  cv::Mat padded_;  // motion-blur work buffers
  cv::Mat accumulator_;
};

}  // namespace ardrone_sim

#endif  // ARDRONE_SIM_CAMERA_H
