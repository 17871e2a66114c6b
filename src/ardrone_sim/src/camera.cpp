#include "ardrone_sim/camera.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "validation.h"
#include "visual_map/floor_geometry.h"
#include "yaml_reader.h"

namespace ardrone_sim
{
namespace
{
constexpr double kDegToRad = M_PI / 180.0;

// Interpolates between two poses (fraction 0 -> a, 1 -> b).
Eigen::Isometry3d interpolate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double fraction)
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const Eigen::Quaterniond qa(a.linear());
  const Eigen::Quaterniond qb(b.linear());
  T.linear() = qa.slerp(fraction, qb).toRotationMatrix();
  T.translation() = (1.0 - fraction) * a.translation() + fraction * b.translation();
  return T;
}
}  // namespace

const char* toString(CameraId id)
{
  return id == CameraId::kFront ? "front" : "bottom";
}

void CameraSetup::validate(const std::string& name) const
{
  const std::string w = "CameraSetup(" + name + ")";
  detail::requireRange(w, "fps", fps, 0.1, 200.0, "must be in [0.1, 200] frames/s");
  detail::requireRange(w, "width_px", width_px, 0, 4096, "must be 0 (model default) or a width up to 4096 px");
  detail::requireRange(w, "height_px", height_px, 0, 4096, "must be 0 (model default) or a height up to 4096 px");
  detail::requireRange(w, "hfov_rad", hfov_rad, 0.0, 3.0, "must be 0 (model default) or a field of view in (0, 3] rad");
  if (has_calibration)
  {
    calibration.validate();
  }
}

visual_map::PinholeCamera resolveCamera(CameraId id, int drone_model, const CameraSetup& setup)
{
  if (setup.has_calibration)
  {
    return visual_map::PinholeCamera(setup.calibration);
  }
  int width = 0;
  int height = 0;
  double hfov = 0.0;
  if (id == CameraId::kBottom)
  {
    width = drone_model == 1 ? 176 : 320;
    height = drone_model == 1 ? 144 : 240;
    hfov = 64.0 * kDegToRad;
  }
  else
  {
    width = drone_model == 1 ? 320 : 640;
    height = drone_model == 1 ? 240 : 360;
    hfov = (drone_model == 1 ? 80.3 : 84.1) * kDegToRad;
  }
  width = setup.width_px > 0 ? setup.width_px : width;
  height = setup.height_px > 0 ? setup.height_px : height;
  hfov = setup.hfov_rad > 0.0 ? setup.hfov_rad : hfov;
  return visual_map::PinholeCamera::fromHorizontalFov(width, height, hfov);
}

visual_map::CameraIntrinsics loadCameraCalibration(const std::string& path)
{
  const std::string context = "camera calibration '" + path + "'";
  if (!std::filesystem::is_regular_file(path))
  {
    throw std::runtime_error(context + ": no such file");
  }
  YAML::Node root;
  try
  {
    root = YAML::LoadFile(path);
  }
  catch (const YAML::Exception& e)
  {
    throw std::runtime_error(context + ": not valid YAML: " + e.what());
  }
  const detail::YamlReader doc(root, context);
  visual_map::CameraIntrinsics in;
  in.width_px = doc.getInt("image_width");
  in.height_px = doc.getInt("image_height");
  const std::vector<double> K = doc.child("camera_matrix", true).getDoubles("data", 9);
  in.fx = K[0];
  in.fy = K[4];
  in.cx = K[2];
  in.cy = K[5];
  const std::string model = doc.getString("distortion_model", "plumb_bob");
  if (model != "plumb_bob")
  {
    doc.fail("distortion_model", "is '" + model + "'; only plumb_bob is supported");
  }
  if (doc.has("distortion_coefficients"))
  {
    const std::vector<double> D = doc.child("distortion_coefficients").getDoubles("data", -1);
    if (D.size() != 5 && D.size() != 4)
    {
      doc.fail("distortion_coefficients.data", "must hold 4 or 5 plumb_bob coefficients");
    }
    for (std::size_t i = 0; i < D.size(); ++i)
    {
      in.distortion[i] = D[i];
    }
  }
  try
  {
    in.validate();
  }
  catch (const std::invalid_argument& e)
  {
    throw std::runtime_error(context + ": " + e.what());
  }
  return in;
}

CameraSimulator::CameraSimulator(CameraId id, const visual_map::PinholeCamera& camera,
                                 const Eigen::Isometry3d& T_base_camera, double fps, const NoiseParams& noise,
                                 uint64_t seed)
    : id_(id),
      camera_(camera),
      T_base_camera_(T_base_camera),
      fps_(fps),
      noise_(noise),
      video_rng_(makeRng(seed, id == CameraId::kFront ? NoiseStream::kVideoFront : NoiseStream::kVideoBottom)),
      image_rng_(makeRng(seed, id == CameraId::kFront ? NoiseStream::kImageFront : NoiseStream::kImageBottom))
{
  if (!(fps_ > 0.0) || !std::isfinite(fps_))
  {
    throw std::invalid_argument("CameraSimulator: fps must be > 0");
  }
  if (noise_.on(noise_.image.enabled) && noise_.image.sigma > 0.0)
  {
    // A table of noise values four frames long; each frame reads it from a random offset.
    const std::size_t frame_bytes =
        static_cast<std::size_t>(camera_.intrinsics().width_px) * camera_.intrinsics().height_px * 3;
    const int n = static_cast<int>(4 * frame_bytes);
    noise_positive_ = cv::Mat::zeros(1, n, CV_8U);
    noise_negative_ = cv::Mat::zeros(1, n, CV_8U);
    Rng table_rng = image_rng_.split();
    uint8_t* pos = noise_positive_.ptr<uint8_t>(0);
    uint8_t* neg = noise_negative_.ptr<uint8_t>(0);
    for (int i = 0; i < n; ++i)
    {
      const long v = std::clamp(std::lround(noise_.image.sigma * table_rng.gaussian()), -255L, 255L);  // NOLINT
      (v >= 0 ? pos[i] : neg[i]) = static_cast<uint8_t>(std::abs(v));
    }
  }
}

Eigen::Vector2d CameraSimulator::blurVector(const Eigen::Isometry3d& T_world_camera,
                                            const Eigen::Isometry3d& T_world_camera_earlier, double half_exposure_s,
                                            double earlier_dt_s) const
{
  const visual_map::CameraIntrinsics& in = camera_.intrinsics();
  const Eigen::Vector2d centre(in.cx, in.cy);
  const Eigen::Vector3d ray = camera_.pixelToRay(centre);
  const visual_map::FloorHit hit = visual_map::intersectFloor(T_world_camera, ray);
  const Eigen::Vector3d p_world = hit.ok() ? Eigen::Vector3d(hit.p_world_m.x(), hit.p_world_m.y(), 0.0)
                                           : Eigen::Vector3d(T_world_camera * (10.0 * ray));
  const Eigen::Vector3d p_earlier = T_world_camera_earlier.inverse() * p_world;
  Eigen::Vector2d px_earlier;
  if (earlier_dt_s <= 0.0 || !camera_.projectPoint(p_earlier, &px_earlier))
  {
    return Eigen::Vector2d::Zero();
  }
  // Image motion over the whole exposure, centred on the capture time.
  return (centre - px_earlier) * (2.0 * half_exposure_s / earlier_dt_s);
}

void CameraSimulator::applyEffects(const Eigen::Vector2d& blur_px, double dt_s, cv::Mat* image)
{
  const NoiseParams& nz = noise_;
  const int w = image->cols;
  const int h = image->rows;
  const double length = blur_px.norm();
  if (nz.on(nz.motion_blur.enabled) && length >= 0.5 && std::isfinite(length))
  {
    // The exposure integrates the image along the motion: the mean of the image shifted to
    // ceil(L) + 1 evenly spaced points of the segment [-b/2, b/2] (integer offsets).
    const Eigen::Vector2d b = blur_px * (std::min(length, 40.0) / length);
    const int samples = std::max(2, static_cast<int>(std::ceil(b.norm())) + 1);
    std::vector<cv::Point> offsets;
    int pad = 0;
    for (int i = 0; i < samples; ++i)
    {
      const double t = static_cast<double>(i) / (samples - 1) - 0.5;
      const cv::Point o(static_cast<int>(std::lround(t * b.x())), static_cast<int>(std::lround(t * b.y())));
      pad = std::max({pad, std::abs(o.x), std::abs(o.y)});
      offsets.push_back(o);
    }
    cv::copyMakeBorder(*image, padded_, pad, pad, pad, pad, cv::BORDER_REFLECT_101);
    accumulator_.create(h, w, CV_32FC3);
    accumulator_.setTo(cv::Scalar::all(0.0));
    for (const cv::Point& o : offsets)
    {
      cv::accumulate(padded_(cv::Rect(pad + o.x, pad + o.y, w, h)), accumulator_);
    }
    accumulator_.convertTo(*image, CV_8U, 1.0 / samples);
  }

  // White balance (per-channel gains as lookup tables) and pixel noise, in one pass.
  uint8_t lut[3][256];
  const bool balance = nz.on(nz.white_balance.enabled);
  if (balance)
  {
    // Channel means from every fourth pixel of every fourth row.
    double sum[3] = {0.0, 0.0, 0.0};
    int count = 0;
    for (int r = 0; r < h; r += 4)
    {
      const uint8_t* p = image->ptr<uint8_t>(r);
      for (int u = 0; u < w; u += 4)
      {
        sum[0] += p[3 * u];
        sum[1] += p[3 * u + 1];
        sum[2] += p[3 * u + 2];
        ++count;
      }
    }
    const cv::Vec3d mean(sum[0] / count, sum[1] / count, sum[2] / count);
    const double lum = (mean[0] + mean[1] + mean[2]) / 3.0;
    if (mean[0] >= 1.0 && mean[1] >= 1.0 && mean[2] >= 1.0)
    {
      cv::Vec3d target;
      for (int ch = 0; ch < 3; ++ch)
      {
        target[ch] = std::clamp(std::pow(lum / mean[ch], nz.white_balance.strength), 0.5, 2.0);
      }
      if (!gains_initialised_)
      {
        gains_ = target;
        gains_initialised_ = true;
      }
      else
      {
        const double alpha = 1.0 - std::exp(-std::max(0.0, dt_s) / nz.white_balance.time_constant_s);
        gains_ += alpha * (target - gains_);
      }
    }
    for (int ch = 0; ch < 3; ++ch)
    {
      for (int v = 0; v < 256; ++v)
      {
        lut[ch][v] = cv::saturate_cast<uint8_t>(v * gains_[ch]);
      }
    }
  }
  if (balance)
  {
    for (int r = 0; r < h; ++r)
    {
      uint8_t* p = image->ptr<uint8_t>(r);
      for (int u = 0; u < w; ++u, p += 3)
      {
        p[0] = lut[0][p[0]];
        p[1] = lut[1][p[1]];
        p[2] = lut[2][p[2]];
      }
    }
  }
  if (!noise_positive_.empty() && image->isContinuous())
  {
    // Saturating add of the positive and subtraction of the negative part: the same as adding
    // the signed noise, since only one of them is non-zero per value.
    const int bytes = static_cast<int>(image->total() * 3);
    const int offset = static_cast<int>(image_rng_.uniform() * static_cast<double>(noise_positive_.cols - bytes));
    cv::Mat flat = image->reshape(1, 1);
    cv::add(flat, noise_positive_.colRange(offset, offset + bytes), flat);
    cv::subtract(flat, noise_negative_.colRange(offset, offset + bytes), flat);
  }
}

void CameraSimulator::step(double time_s, double step_s, bool active, const DroneState& truth,
                           const std::deque<Eigen::Isometry3d>& T_world_base_history, FloorRenderer* renderer)
{
  const double due_s = static_cast<double>(next_frame_index_) / fps_;
  if (time_s + 1e-9 < due_s)
  {
    return;
  }
  next_frame_index_ = static_cast<uint64_t>(std::floor(time_s * fps_ + 1e-9)) + 1;
  if (!active || T_world_base_history.empty())
  {
    return;
  }
  ++frame_number_;
  const NoiseParams& nz = noise_;
  if (nz.on(nz.frame_drops.enabled) && video_rng_.uniform() < nz.frame_drops.probability)
  {
    return;
  }
  const Eigen::Isometry3d T_world_camera =
      visual_map::cameraPoseInWorld(truth.roll_rad, truth.pitch_rad, truth.yaw_rad, truth.position_m, T_base_camera_);
  CameraFrame frame;
  frame.camera = id_;
  frame.frame_number = frame_number_;
  frame.capture_time_s = time_s;
  renderer->render(camera_, T_world_camera, &frame.image_rgb);

  Eigen::Vector2d blur = Eigen::Vector2d::Zero();
  const double half_exposure = 0.5 * nz.motion_blur.exposure_s;
  if (nz.on(nz.motion_blur.enabled) && half_exposure > 0.0 && T_world_base_history.size() >= 2)
  {
    // The pose half an exposure earlier, interpolated in the per-step history.
    const double back = half_exposure / step_s;
    const std::size_t n = T_world_base_history.size();
    const std::size_t i0 = std::min(static_cast<std::size_t>(back), n - 2);
    const double frac = std::min(1.0, back - static_cast<double>(i0));
    const Eigen::Isometry3d earlier =
        interpolate(T_world_base_history[n - 1 - i0], T_world_base_history[n - 2 - i0], frac);
    const double earlier_dt = (static_cast<double>(i0) + frac) * step_s;
    blur = blurVector(T_world_camera, earlier * T_base_camera_, half_exposure, earlier_dt);
  }
  const double frame_dt = last_capture_s_ < 0.0 ? 0.0 : time_s - last_capture_s_;
  last_capture_s_ = time_s;
  applyEffects(blur, frame_dt, &frame.image_rgb);

  double delivery = time_s;
  if (nz.on(nz.video_latency.enabled))
  {
    delivery += nz.video_latency.latency_s + nz.video_latency.jitter_s * (2.0 * video_rng_.uniform() - 1.0);
  }
  delivery = std::max({delivery, time_s, last_delivery_s_});
  last_delivery_s_ = delivery;
  frame.delivery_time_s = delivery;
  pending_.push_back(std::move(frame));
}

void CameraSimulator::collect(double time_s, std::vector<CameraFrame>* out)
{
  while (!pending_.empty() && pending_.front().delivery_time_s <= time_s + 1e-9)
  {
    out->push_back(std::move(pending_.front()));
    pending_.pop_front();
  }
}

}  // namespace ardrone_sim
