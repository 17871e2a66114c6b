#include "localizer/ros/conversions.h"

#include <cmath>
#include <cstring>
#include <sstream>
#include <vector>

#include <tf2/LinearMath/Quaternion.h>

namespace localizer
{
namespace
{
bool setWhy(std::string* why, const std::string& text)
{
  if (why != nullptr)
  {
    *why = text;
  }
  return false;
}

bool descriptorMatrix(uint8_t format, uint32_t length, std::size_t rows, const std::vector<uint8_t>& data, cv::Mat* out,
                      DescriptorFormat* fmt, std::string* why)
{
  std::size_t elem = 0;
  if (format == ardrone_msgs::FrameFeatures::FORMAT_FLOAT32)
  {
    *fmt = DescriptorFormat::kFloat32;
    elem = 4;
  }
  else if (format == ardrone_msgs::FrameFeatures::FORMAT_BINARY)
  {
    *fmt = DescriptorFormat::kBinary;
    elem = 1;
  }
  else
  {
    return setWhy(why, "unknown descriptor_format " + std::to_string(format));
  }
  if (rows > 0 && length == 0)
  {
    return setWhy(why, "descriptor_length is 0");
  }
  if (data.size() != rows * length * elem)
  {
    std::ostringstream ss;
    ss << "descriptor_data holds " << data.size() << " bytes, expected " << rows << " x " << length << " x " << elem;
    return setWhy(why, ss.str());
  }
  out->create(static_cast<int>(rows), static_cast<int>(length), elem == 4 ? CV_32F : CV_8U);
  if (!data.empty())
  {
    // Little-endian float32 on the wire, as on every platform this runs on.
    std::memcpy(out->data, data.data(), data.size());
  }
  return true;
}
}  // namespace

bool fromMsg(const ardrone_msgs::FrameFeatures& msg, Frame* frame, std::string* why)
{
  const std::size_t n = msg.x.size();
  if (msg.y.size() != n)
  {
    return setWhy(why, "x and y differ in length");
  }
  frame->stamp_s = msg.header.stamp.toSec();
  frame->keypoints_px.clear();
  frame->keypoints_px.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    frame->keypoints_px.emplace_back(msg.x[i], msg.y[i]);
  }
  return descriptorMatrix(msg.descriptor_format, msg.descriptor_length, n, msg.descriptor_data, &frame->descriptors,
                          &frame->format, why);
}

bool mergeCells(const ardrone_msgs::FeatureCells& msg, FeatureMap* map, std::string* why)
{
  const std::size_t n = msg.cell_x.size();
  if (msg.cell_y.size() != n || msg.x.size() != n || msg.y.size() != n || msg.response.size() != n)
  {
    return setWhy(why, "cell_x, cell_y, x, y and response differ in length");
  }
  cv::Mat desc;
  DescriptorFormat fmt = DescriptorFormat::kFloat32;
  if (!descriptorMatrix(msg.descriptor_format, msg.descriptor_length, n, msg.descriptor_data, &desc, &fmt, why))
  {
    return false;
  }
  std::vector<Eigen::Vector2i> cells(n);
  std::vector<Eigen::Vector2d> positions(n);
  std::vector<float> responses(msg.response.begin(), msg.response.end());
  for (std::size_t i = 0; i < n; ++i)
  {
    cells[i] = Eigen::Vector2i(msg.cell_x[i], msg.cell_y[i]);
    positions[i] = Eigen::Vector2d(msg.x[i], msg.y[i]);
  }
  return map->upsert(fmt, msg.cell_size, cells, positions, responses, desc, why, msg.header.stamp.toSec());
}

bool fromMsg(const sensor_msgs::CameraInfo& msg, visual_map::CameraIntrinsics* intrinsics, std::string* why)
{
  visual_map::CameraIntrinsics in;
  in.fx = msg.K[0];
  in.fy = msg.K[4];
  in.cx = msg.K[2];
  in.cy = msg.K[5];
  in.width_px = static_cast<int>(msg.width);
  in.height_px = static_cast<int>(msg.height);
  if (!msg.distortion_model.empty() && msg.distortion_model != "plumb_bob" &&
      msg.distortion_model != "rational_polynomial")
  {
    return setWhy(why, "distortion model '" + msg.distortion_model + "' is not plumb_bob");
  }
  if (msg.D.size() > 5)
  {
    for (std::size_t i = 5; i < msg.D.size(); ++i)
    {
      if (msg.D[i] != 0.0)
      {
        return setWhy(why, "distortion coefficients beyond the fifth are not supported");
      }
    }
  }
  for (std::size_t i = 0; i < 5 && i < msg.D.size(); ++i)
  {
    in.distortion[i] = msg.D[i];
  }
  try
  {
    in.validate();
  }
  catch (const std::invalid_argument& e)
  {
    return setWhy(why, std::string("camera_info: ") + e.what());
  }
  *intrinsics = in;
  return true;
}

bool covarianceFromOdometry(const nav_msgs::Odometry& msg, Eigen::Matrix3d* cov)
{
  const auto& c = msg.pose.covariance;
  if (c[0] == -1.0)
  {
    return false;
  }
  const int idx[3] = {0, 1, 5};
  Eigen::Matrix3d m;
  bool any = false;
  for (int r = 0; r < 3; ++r)
  {
    for (int k = 0; k < 3; ++k)
    {
      m(r, k) = c[static_cast<std::size_t>(6 * idx[r] + idx[k])];
      any = any || m(r, k) != 0.0;
    }
  }
  if (!any)
  {
    return false;
  }
  *cov = m;
  return true;
}

geometry_msgs::PoseWithCovarianceStamped toPoseMsg(const LocalizationOutcome& out, const PoseEstimate& estimate,
                                                   const ros::Time& stamp, const std::string& map_frame)
{
  geometry_msgs::PoseWithCovarianceStamped msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = map_frame;
  msg.pose.pose.position.x = out.corrected.x_m;
  msg.pose.pose.position.y = out.corrected.y_m;
  msg.pose.pose.position.z = estimate.p_map_base_m.z();
  tf2::Quaternion q;
  q.setRPY(estimate.roll_rad, estimate.pitch_rad, out.corrected.yaw_rad);
  msg.pose.pose.orientation.x = q.x();
  msg.pose.pose.orientation.y = q.y();
  msg.pose.pose.orientation.z = q.z();
  msg.pose.pose.orientation.w = q.w();
  auto& c = msg.pose.covariance;
  for (double& v : c)
  {
    v = 0.0;
  }
  c[6 * 2 + 2] = kUnmeasuredVariance;
  c[6 * 3 + 3] = kUnmeasuredVariance;
  c[6 * 4 + 4] = kUnmeasuredVariance;
  const int idx[3] = {0, 1, 5};
  for (int r = 0; r < 3; ++r)
  {
    for (int k = 0; k < 3; ++k)
    {
      c[static_cast<std::size_t>(6 * idx[r] + idx[k])] = out.covariance(r, k);
    }
  }
  return msg;
}

ardrone_msgs::LocalizationResult toResultMsg(const LocalizationOutcome& out, Mode mode, const ros::Time& stamp,
                                             const std::string& map_frame, double latency_s)
{
  ardrone_msgs::LocalizationResult msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = map_frame;
  msg.success = out.fix();
  msg.status = out.fix() ? std::string(toString(out.status)) : std::string(toString(out.status)) + ": " + out.message;
  msg.mode = toString(mode);
  msg.lost = out.lost;
  msg.found = out.found;
  msg.relocalized = out.status == Status::kRelocalized || (out.found && out.fix());
  msg.frame_features = static_cast<uint32_t>(out.frame_features);
  msg.map_features = static_cast<uint32_t>(out.map_features);
  msg.matches = static_cast<uint32_t>(out.matches);
  msg.inliers = static_cast<uint32_t>(out.inliers);
  msg.ransac_iterations = static_cast<uint32_t>(std::max(0, out.ransac_iterations));
  msg.confidence = out.confidence;
  msg.translation.x = out.translation_m.x();
  msg.translation.y = out.translation_m.y();
  msg.sigma_x = out.sigma_x_m;
  msg.sigma_y = out.sigma_y_m;
  msg.yaw_corrected = out.yaw_corrected;
  msg.yaw_correction = out.yaw_correction_rad;
  msg.estimated.x = out.estimated.x_m;
  msg.estimated.y = out.estimated.y_m;
  msg.estimated.theta = out.estimated.yaw_rad;
  const Pose2d& c = out.fix() ? out.corrected : out.estimated;
  msg.corrected.x = c.x_m;
  msg.corrected.y = c.y_m;
  msg.corrected.theta = c.yaw_rad;
  msg.latency = latency_s;
  return msg;
}

visualization_msgs::MarkerArray toMarkers(const LocalizationOutcome& out, const ros::Time& stamp,
                                          const std::string& map_frame, double z_m)
{
  visualization_msgs::MarkerArray array;
  auto base = [&](const char* ns, int type)
  {
    visualization_msgs::Marker m;
    m.header.stamp = stamp;
    m.header.frame_id = map_frame;
    m.ns = ns;
    m.id = 0;
    m.type = type;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.scale.x = 0.005;
    m.color.a = 1.0;
    return m;
  };
  auto point = [&](const Eigen::Vector2d& p)
  {
    geometry_msgs::Point q;
    q.x = p.x();
    q.y = p.y();
    q.z = z_m;
    return q;
  };
  visualization_msgs::Marker inliers = base("inliers", visualization_msgs::Marker::LINE_LIST);
  inliers.color.g = 1.0;
  visualization_msgs::Marker outliers = base("outliers", visualization_msgs::Marker::LINE_LIST);
  outliers.color.r = 1.0;
  outliers.color.a = 0.5;
  for (std::size_t i = 0; i < out.pairs.size(); ++i)
  {
    visualization_msgs::Marker& m = i < out.inlier.size() && out.inlier[i] ? inliers : outliers;
    m.points.push_back(point(out.pairs[i].frame_m));
    m.points.push_back(point(out.pairs[i].map_m));
  }
  visualization_msgs::Marker window = base("window", visualization_msgs::Marker::LINE_STRIP);
  window.color.b = 1.0;
  window.scale.x = 0.01;
  const double h = out.window_half_extent_m;
  const Eigen::Vector2d c = out.window_centre_m;
  if (h > 0.0)
  {
    for (const Eigen::Vector2d& d : {Eigen::Vector2d(-h, -h), Eigen::Vector2d(h, -h), Eigen::Vector2d(h, h),
                                     Eigen::Vector2d(-h, h), Eigen::Vector2d(-h, -h)})
    {
      window.points.push_back(point(c + d));
    }
  }
  for (visualization_msgs::Marker* m : {&inliers, &outliers, &window})
  {
    if (m->points.empty())
    {
      m->action = visualization_msgs::Marker::DELETE;
    }
    array.markers.push_back(*m);
  }
  return array;
}

}  // namespace localizer
