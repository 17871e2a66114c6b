#ifndef ARDRONE_SIM_SIMULATOR_H
#define ARDRONE_SIM_SIMULATOR_H

#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "ardrone_sim/camera.h"
#include "ardrone_sim/command.h"
#include "ardrone_sim/motion_model.h"
#include "ardrone_sim/mounts.h"
#include "ardrone_sim/noise.h"
#include "ardrone_sim/renderer.h"
#include "ardrone_sim/sensor_model.h"
#include "ardrone_sim/world.h"

namespace ardrone_sim
{
// Where the drone starts: landed at (x_m, y_m), heading yaw_rad, on a surface of height z_m
// (0 = the floor; base_link then sits MotionParams::landedHeight() above it).
struct InitialPose
{
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
  double yaw_rad = 0.0;
};

// Everything the simulation model needs (the ROS-free part of config/sim.yaml).
struct SimParams
{
  uint64_t seed = 1;
  double step_s = 0.005;  // 5 ms: the model step and the 200 Hz sensor sampling of 3.1.2
  InitialPose initial_pose;
  MotionParams motion;
  SensorParams sensors;  // drone model, sonar, magnetic field
  NoiseParams noise;
  CameraSetup bottom_camera;
  CameraSetup front_camera;
  RenderParams render;
  // video:video_channel: 0 front, 1 bottom; on AR.Drone 1 also 2 (front + bottom inset) and
  // 3 (bottom + front inset), which stream both cameras.
  int video_channel = 1;

  void validate() const;
};

// The simulated AR.Drone: motion model + sensor model + cameras over a world. Step it at step_s;
// read the truth, the latest navdata sample and the delivered video frames. ROS-free: the node
// and the protocol emulator both drive this class.
class Simulator
{
public:
  // Throws std::invalid_argument for bad parameters (including an initial pose whose z does not
  // match the surface under it).
  Simulator(const SimParams& params, std::shared_ptr<const World> world,
            const SensorMounts& mounts = SensorMounts::defaults());

  // The command applied from the next step on (sanitised: non-finite -> hover, clamped).
  TwistConversion setCommand(const PilotCommand& command);
  const PilotCommand& command() const
  {
    return command_;
  }
  bool takeoff();
  bool land();
  bool toggleEmergency();
  // New motion parameters from the next step on (the emulator's AT*CONFIG control keys); throws
  // std::invalid_argument and keeps the old ones if they are bad.
  void setMotionParams(const MotionParams& params);
  // /ardrone/flattrim: accepted on the ground only.
  bool flatTrim();

  int videoChannel() const
  {
    return video_channel_;
  }
  int videoChannelCount() const;
  // ardrone_autonomy setcamchannel: channel modulo the channel count.
  void setVideoChannel(int channel);
  // ardrone_autonomy togglecam: the next channel.
  void toggleCamera();
  bool cameraActive(CameraId id) const;

  // Advances the simulation by one step_s.
  void step();

  double time() const
  {
    return truth().time_s;
  }
  uint64_t stepCount() const
  {
    return steps_;
  }
  const DroneState& truth() const
  {
    return motion_.state();
  }
  const SensorSample& sensors() const
  {
    return sensors_.sample();
  }
  // The current velocity-estimate error (reported - true, heading frame, m/s).
  const Eigen::Vector2d& velocityError() const
  {
    return sensors_.velocityError();
  }
  // The frames delivered since the last call (video latency elapsed), in delivery order.
  std::vector<CameraFrame> takeFrames();

  const visual_map::PinholeCamera& camera(CameraId id) const;
  // T_world_camera of the camera at the current true pose.
  Eigen::Isometry3d cameraPose(CameraId id) const;
  // Noise-free render of a camera at the current true pose (RGB).
  void render(CameraId id, cv::Mat* image_rgb);

  const World& world() const
  {
    return *world_;
  }
  const SimParams& params() const
  {
    return params_;
  }
  const SensorMounts& mounts() const
  {
    return mounts_;
  }

private:
  CameraSimulator& cameraSim(CameraId id);

  SimParams params_;
  std::shared_ptr<const World> world_;
  SensorMounts mounts_;
  MotionModel motion_;
  SensorModel sensors_;
  WanderProcess wander_;
  FloorRenderer renderer_;
  CameraSimulator front_;
  CameraSimulator bottom_;
  PilotCommand command_;
  int video_channel_ = 1;
  uint64_t steps_ = 0;
  std::deque<Eigen::Isometry3d> pose_history_;
  std::size_t pose_history_length_ = 2;
  std::vector<CameraFrame> delivered_;
};

}  // namespace ardrone_sim

#endif  // ARDRONE_SIM_SIMULATOR_H
