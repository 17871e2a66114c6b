#include "ardrone_sim/simulator.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "ardrone_protocol/config_keys.h"
#include "validation.h"

namespace ardrone_sim
{
namespace
{
const SimParams& validated(const SimParams& params, const std::shared_ptr<const World>& world)
{
  params.validate();
  if (!world)
  {
    throw std::invalid_argument("Simulator: no world");
  }
  const InitialPose& p = params.initial_pose;
  const double surface = world->groundHeight(p.x_m, p.y_m);
  if (std::abs(surface - p.z_m) > 0.01)
  {
    std::ostringstream os;
    os << "SimParams: initial_pose.z = " << p.z_m << " m, but the surface at (" << p.x_m << ", " << p.y_m << ") is at "
       << surface << " m (initial_pose.z is the height of the surface the drone stands on)";
    throw std::invalid_argument(os.str());
  }
  return params;
}

bool channelShows(int drone_model, int channel, CameraId id)
{
  if (drone_model == 1 && (channel == 2 || channel == 3))
  {
    return true;  // picture-in-picture: both cameras stream
  }
  return id == CameraId::kFront ? channel == 0 : channel == 1;
}
}  // namespace

void SimParams::validate() const
{
  detail::requireRange("SimParams", "step_s", step_s, 0.001, 0.02, "must be in [0.001, 0.02] s");
  const InitialPose& p = initial_pose;
  detail::requireFinite("SimParams", "initial_pose.x_m", p.x_m);
  detail::requireFinite("SimParams", "initial_pose.y_m", p.y_m);
  detail::requireNonNegative("SimParams", "initial_pose.z_m", p.z_m);
  detail::requireFinite("SimParams", "initial_pose.yaw_rad", p.yaw_rad);
  motion.validate();
  sensors.validate();
  noise.validate();
  bottom_camera.validate("bottom");
  front_camera.validate("front");
  render.validate();
  const int channels = ardrone_protocol::videoChannelCount(sensors.drone_model);
  if (video_channel < 0 || video_channel >= channels)
  {
    detail::fail("SimParams", "video_channel", video_channel,
                 sensors.drone_model == 1 ? "must be 0..3 on an AR.Drone 1" : "must be 0 (front) or 1 (bottom)");
  }
}

Simulator::Simulator(const SimParams& params, std::shared_ptr<const World> world, const SensorMounts& mounts)
    : params_(validated(params, world)),
      world_(std::move(world)),
      mounts_(mounts),
      motion_(params_.motion, params_.initial_pose.x_m, params_.initial_pose.y_m, params_.initial_pose.z_m,
              params_.initial_pose.yaw_rad),
      sensors_(params_.sensors, params_.noise, params_.seed, mounts_.T_base_sonar),
      wander_(params_.noise.wander, makeRng(params_.seed, NoiseStream::kWander)),
      renderer_(world_, params_.render),
      front_(CameraId::kFront, resolveCamera(CameraId::kFront, params_.sensors.drone_model, params_.front_camera),
             mounts_.T_base_front_camera, params_.front_camera.fps, params_.noise, params_.seed),
      bottom_(CameraId::kBottom, resolveCamera(CameraId::kBottom, params_.sensors.drone_model, params_.bottom_camera),
              mounts_.T_base_bottom_camera, params_.bottom_camera.fps, params_.noise, params_.seed),
      video_channel_(params_.video_channel)
{
  // Enough true poses to look half an exposure back for the motion blur.
  const double back_s = 0.5 * params_.noise.motion_blur.exposure_s;
  pose_history_length_ = 2 + static_cast<std::size_t>(std::ceil(back_s / params_.step_s));
  pose_history_.push_back(motion_.state().pose());
}

TwistConversion Simulator::setCommand(const PilotCommand& command)
{
  const TwistConversion c = sanitizeCommand(command);
  command_ = c.command;
  return c;
}

bool Simulator::takeoff()
{
  return motion_.takeoff();
}

bool Simulator::land()
{
  return motion_.land();
}

bool Simulator::toggleEmergency()
{
  return motion_.toggleEmergency();
}

void Simulator::setMotionParams(const MotionParams& params)
{
  motion_.setParams(params);
  params_.motion = params;
}

bool Simulator::flatTrim()
{
  return sensors_.flatTrim(motion_.state());
}

int Simulator::videoChannelCount() const
{
  return ardrone_protocol::videoChannelCount(params_.sensors.drone_model);
}

void Simulator::setVideoChannel(int channel)
{
  const int n = videoChannelCount();
  video_channel_ = ((channel % n) + n) % n;
}

void Simulator::toggleCamera()
{
  setVideoChannel(video_channel_ + 1);
}

bool Simulator::cameraActive(CameraId id) const
{
  return channelShows(params_.sensors.drone_model, video_channel_, id);
}

void Simulator::step()
{
  const double dt = params_.step_s;
  ++steps_;
  const Eigen::Vector3d disturbance =
      params_.noise.on(params_.noise.wander.enabled) ? wander_.step(dt) : Eigen::Vector3d::Zero();
  const Eigen::Vector3d& p = motion_.state().position_m;
  motion_.step(dt, command_, disturbance, world_->groundHeight(p.x(), p.y()));
  const DroneState& truth = motion_.state();

  pose_history_.push_back(truth.pose());
  while (pose_history_.size() > pose_history_length_)
  {
    pose_history_.pop_front();
  }
  front_.step(truth.time_s, dt, cameraActive(CameraId::kFront), truth, pose_history_, &renderer_);
  bottom_.step(truth.time_s, dt, cameraActive(CameraId::kBottom), truth, pose_history_, &renderer_);
  front_.collect(truth.time_s, &delivered_);
  bottom_.collect(truth.time_s, &delivered_);

  sensors_.update(truth, *world_, dt);
  sensors_.setVideoFrameNumber(
      cameraSim(cameraActive(CameraId::kBottom) ? CameraId::kBottom : CameraId::kFront).frameNumber());
}

std::vector<CameraFrame> Simulator::takeFrames()
{
  std::vector<CameraFrame> out;
  out.swap(delivered_);
  return out;
}

CameraSimulator& Simulator::cameraSim(CameraId id)
{
  return id == CameraId::kFront ? front_ : bottom_;
}

const visual_map::PinholeCamera& Simulator::camera(CameraId id) const
{
  return id == CameraId::kFront ? front_.camera() : bottom_.camera();
}

Eigen::Isometry3d Simulator::cameraPose(CameraId id) const
{
  const Eigen::Isometry3d& mount = id == CameraId::kFront ? mounts_.T_base_front_camera : mounts_.T_base_bottom_camera;
  const DroneState& s = motion_.state();
  return visual_map::cameraPoseInWorld(s.roll_rad, s.pitch_rad, s.yaw_rad, s.position_m, mount);
}

void Simulator::render(CameraId id, cv::Mat* image_rgb)
{
  renderer_.render(camera(id), cameraPose(id), image_rgb);
}

}  // namespace ardrone_sim
