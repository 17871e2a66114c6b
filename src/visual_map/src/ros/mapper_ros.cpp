#include "visual_map/ros/mapper_ros.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/image_encodings.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <visualization_msgs/MarkerArray.h>
#include <boost/make_shared.hpp>
#include <opencv2/imgproc.hpp>

#include "ardrone_common/ros/param_reader.h"
#include "ardrone_common/ros/tf_wait.h"
#include "visual_map/map_io.h"
#include "visual_map/ros/conversions.h"

namespace visual_map
{
namespace
{
constexpr char kLogger[] = "visual_map";

double msSince(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void addTime(double ms, double* sum, double* max)
{
  *sum += ms;
  *max = std::max(*max, ms);
}

// octomap_server's height colouring: hue along the normalised height.
std_msgs::ColorRGBA heightColor(double h01)
{
  const double h = (1.0 - std::clamp(h01, 0.0, 1.0)) * 0.8 * 6.0;
  const int i = static_cast<int>(std::floor(h));
  const double f = (i % 2 == 0) ? 1.0 - (h - i) : h - i;
  const double v = 1.0, n = v * (1.0 - f);
  std_msgs::ColorRGBA c;
  c.a = 1.0;
  switch (i)
  {
    case 6:
    case 0:
      c.r = v, c.g = n, c.b = 0;
      break;
    case 1:
      c.r = n, c.g = v, c.b = 0;
      break;
    case 2:
      c.r = 0, c.g = v, c.b = n;
      break;
    case 3:
      c.r = 0, c.g = n, c.b = v;
      break;
    case 4:
      c.r = n, c.g = 0, c.b = v;
      break;
    default:
      c.r = v, c.g = 0, c.b = n;
      break;
  }
  return c;
}

MapperNodeParams readMapperParams(const ros::NodeHandle& pnh)
{
  MapperNodeParams p;
  ardrone_common::ParamSchema schema("visual_map parameters");
  declareParams(schema, p);
  ardrone_common::readParams(schema, pnh);
  p.validate();
  return p;
}

}  // namespace

void MapperRos::skip(Counters* c, const std::string& reason)
{
  ++c->skipped[reason];
}

void MapperRos::track(Counters* c, std::uint32_t seq)
{
  if (c->received > 0 && seq > c->last_seq + 1)
    c->dropped += seq - c->last_seq - 1;
  c->last_seq = seq;
  ++c->received;
}

std::string MapperRos::statsYaml() const
{
  std::ostringstream y;
  auto add = [&y](const char* name, const Counters& c)
  {
    y << name << ":\n  received: " << c.received << "\n  dropped_before_callback: " << c.dropped
      << "\n  used: " << c.used << "\n  mean_ms: " << (c.used ? c.ms_sum / c.used : 0.0) << "\n  max_ms: " << c.ms_max
      << "\n  skipped: {";
    bool first = true;
    for (const auto& kv : c.skipped)
    {
      y << (first ? "" : ", ") << kv.first << ": " << kv.second;
      first = false;
    }
    y << "}\n";
  };
  y << "# visual_map counters at save time (not part of the map; the manifest does not list this file)\n";
  y << "mapping: " << (mapping_ ? "true" : "false") << "\n";
  add("images", texture_counts_);
  add("frame_features", feature_counts_);
  add("sonar", sonar_counts_);
  y << "cells: " << features_.size() << "\ntiles: " << texture_.tileCount()
    << "\nelevation_leaves: " << elevation_.leafCount() << "\n";
  return y.str();
}

MapperRos::MapperRos(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh),
      private_nh_(private_nh),
      params_(readMapperParams(private_nh)),
      texture_(params_.texture),
      features_(params_.features),
      elevation_(params_.elevation),
      mapping_(params_.mapping),
      tf_buffer_(ros::Duration(30.0)),
      tf_listener_(tf_buffer_, nh)
{
  if (!params_.map_dir.empty())
  {
    try
    {
      const std::string summary = loadMapDirectory(params_.map_dir, &texture_, &features_, &elevation_);
      ROS_INFO_NAMED(kLogger, "loaded %s: %s", params_.map_dir.c_str(), summary.c_str());
    }
    catch (const MapIoError& e)
    {
      throw std::invalid_argument(std::string("map_dir: ") + e.what());
    }
  }
  texture_pub_ = nh_.advertise<sensor_msgs::Image>("visual_map/texture", 1, true);
  texture_cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("visual_map/texture_cloud", 1, true);
  features_cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("visual_map/features", 1, true);
  cells_pub_ = nh_.advertise<ardrone_msgs::FeatureCells>("visual_map/feature_cells", 50);
  snapshot_pub_ = nh_.advertise<ardrone_msgs::FeatureCells>("visual_map/feature_cells_snapshot", 1, true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("visual_map/elevation_markers", 1, true);
  elevation_cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("visual_map/elevation_cloud", 1, true);
  frame_done_pub_ = nh_.advertise<std_msgs::Header>("visual_map/frame_done", 20);

  info_sub_ = nh_.subscribe("ardrone/bottom/camera_info", 5, &MapperRos::onCameraInfo, this);
  image_sub_ = nh_.subscribe("ardrone/bottom/image_raw", 10, &MapperRos::onImage, this);
  features_sub_ = nh_.subscribe("visual_map/frame_features", 20, &MapperRos::onFeatures, this);
  sonar_sub_ = nh_.subscribe("ardrone/sonar", 50, &MapperRos::onSonar, this);

  set_mapping_srv_ = nh_.advertiseService("visual_map/set_mapping", &MapperRos::onSetMapping, this);
  save_srv_ = nh_.advertiseService("visual_map/save", &MapperRos::onSave, this);
  load_srv_ = nh_.advertiseService("visual_map/load", &MapperRos::onLoad, this);

  updater_.setHardwareID("visual_map");
  updater_.add("visual_map", this, &MapperRos::diagnose);
  publish_timer_ = nh_.createTimer(ros::Duration(params_.publish_period_s), &MapperRos::onPublishTimer, this);
  publishSnapshot();
  ROS_INFO_NAMED(kLogger, "visual_map: mapping %s, texture %.4f m/px (%s), cells %.3f m (%s), voxels %.3f m",
                 mapping_ ? "on" : "off", params_.texture.resolution_m_per_px, params_.texture_overlap.c_str(),
                 params_.features.cell_size_m, params_.feature_policy.c_str(), params_.elevation.resolution_m);
}

MapperRos::~MapperRos()
{
  if (!params_.save_on_exit)
    return;
  try
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // At shutdown rosconsole may already be gone: the summary goes to stderr.
    const std::string saved = save(params_.save_dir);
    std::fprintf(stderr, "visual_map: %s\n%s", saved.c_str(), statsYaml().c_str());
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "visual_map: save on exit failed: %s\n", e.what());
  }
}

bool MapperRos::poseAt(const std::string& frame, const ros::Time& stamp, Eigen::Isometry3d* T, std::string* reason)
{
  try
  {
    if (params_.pose_frame.empty())
    {
      const geometry_msgs::TransformStamped t =
          ardrone_common::lookupWaitingWall(tf_buffer_, params_.map_frame, frame, stamp, params_.tf_timeout_s);
      *T = ros_conversions::toIsometry(t.transform);
    }
    else
    {
      // Another pose source for the same drone (the simulator's truth): its pose at the stamp, and
      // the sensor's static mount.
      const geometry_msgs::TransformStamped body = ardrone_common::lookupWaitingWall(
          tf_buffer_, params_.map_frame, params_.pose_frame, stamp, params_.tf_timeout_s);
      const geometry_msgs::TransformStamped mount =
          ardrone_common::lookupWaitingWall(tf_buffer_, params_.base_frame, frame, ros::Time(0), params_.tf_timeout_s);
      *T = ros_conversions::toIsometry(body.transform) * ros_conversions::toIsometry(mount.transform);
    }
  }
  catch (const tf2::ExtrapolationException& e)
  {
    // Older or newer than what the buffer holds: compare with the latest pose of the chain.
    const std::string& target = params_.pose_frame.empty() ? frame : params_.pose_frame;
    bool old = std::string(e.what()).find("past") != std::string::npos;
    try
    {
      old = stamp < tf_buffer_.lookupTransform(params_.map_frame, target, ros::Time(0)).header.stamp;
    }
    catch (const tf2::TransformException&)
    {
    }
    // Older than any pose this node ever got (the pose source had not started yet at the stamp,
    // e.g. the first camera frames of a run): not late, there was never a pose to forget.
    const bool before_start = first_pose_stamp_.isZero() || stamp < first_pose_stamp_;
    *reason = old ? (before_start ? "no_pose_yet" : "no_pose_too_old") : "no_pose_too_new";
    ROS_WARN_THROTTLE_NAMED(5.0, kLogger, "no pose of %s at %.3f: %s", frame.c_str(), stamp.toSec(), e.what());
    return false;
  }
  catch (const tf2::TransformException& e)
  {
    *reason = "no_pose";
    ROS_WARN_THROTTLE_NAMED(5.0, kLogger, "no pose of %s at %.3f: %s", frame.c_str(), stamp.toSec(), e.what());
    return false;
  }
  if (!T->matrix().allFinite())
  {
    *reason = "invalid_pose";
    return false;
  }
  if (first_pose_stamp_.isZero() || stamp < first_pose_stamp_)
    first_pose_stamp_ = stamp;
  return true;
}

void MapperRos::onCameraInfo(const sensor_msgs::CameraInfoConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(mutex_);
  try
  {
    auto camera = std::make_unique<PinholeCamera>(ros_conversions::cameraFromMsg(*msg));
    camera_ = std::move(camera);
  }
  catch (const std::invalid_argument& e)
  {
    ROS_WARN_THROTTLE_NAMED(5.0, kLogger, "camera_info refused: %s", e.what());
  }
}

bool MapperRos::cameraFor(int width, int height, std::string* reason)
{
  if (!camera_)
  {
    *reason = "no_camera_info";
    return false;
  }
  if (camera_->intrinsics().width_px != width || camera_->intrinsics().height_px != height)
  {
    *reason = "camera_info_size_mismatch";
    return false;
  }
  return true;
}

void MapperRos::onImage(const sensor_msgs::ImageConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(mutex_);
  track(&texture_counts_, msg->header.seq);
  if (!mapping_)
    return;
  std::string reason;
  if (!cameraFor(static_cast<int>(msg->width), static_cast<int>(msg->height), &reason))
  {
    skip(&texture_counts_, reason);
    return;
  }
  cv::Mat rgb;
  try
  {
    const cv_bridge::CvImageConstPtr image = cv_bridge::toCvShare(msg);
    if (msg->encoding == sensor_msgs::image_encodings::BGR8)
      cv::cvtColor(image->image, rgb, cv::COLOR_BGR2RGB);
    else if (msg->encoding == sensor_msgs::image_encodings::RGB8 ||
             msg->encoding == sensor_msgs::image_encodings::MONO8)
      rgb = image->image;
    else
    {
      skip(&texture_counts_, "bad_encoding");
      return;
    }
  }
  catch (const cv_bridge::Exception& e)
  {
    skip(&texture_counts_, "bad_encoding");
    return;
  }
  Eigen::Isometry3d T;
  if (!poseAt(msg->header.frame_id, msg->header.stamp, &T, &reason))
  {
    skip(&texture_counts_, reason);
    return;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const FrameSkip s = texture_.insert(rgb, *camera_, T);
  if (s != FrameSkip::kNone)
  {
    skip(&texture_counts_, toString(s));
    return;
  }
  ++texture_counts_.used;
  addTime(msSince(t0), &texture_counts_.ms_sum, &texture_counts_.ms_max);
  texture_dirty_ = true;
}

void MapperRos::onFeatures(const ardrone_msgs::FrameFeaturesConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(mutex_);
  // Whatever happens to the frame, /visual_map/frame_done carries its header once the mapper is
  // through with it (and its cells are out): the simulator's lockstep waits for it.
  struct FrameDone
  {
    const ros::Publisher& pub;
    const std_msgs::Header& header;
    ~FrameDone()
    {
      pub.publish(header);
    }
  } done{frame_done_pub_, msg->header};
  track(&feature_counts_, msg->header.seq);
  if (!mapping_)
    return;
  std::string reason;
  if (!cameraFor(static_cast<int>(msg->image_width), static_cast<int>(msg->image_height), &reason))
  {
    skip(&feature_counts_, reason);
    return;
  }
  FrameFeatureSet frame;
  DescriptorLayout layout;
  if (!ros_conversions::fromMsg(*msg, &frame, &layout, &reason))
  {
    ROS_WARN_THROTTLE_NAMED(5.0, kLogger, "frame_features refused: %s", reason.c_str());
    skip(&feature_counts_, "bad_message");
    return;
  }
  Eigen::Isometry3d T;
  if (!poseAt(msg->header.frame_id, msg->header.stamp, &T, &reason))
  {
    skip(&feature_counts_, reason);
    return;
  }
  // The texture map's frame checks apply to the feature map too: a tilted or blurred frame maps
  // its keypoints wrongly as much as its pixels.
  const Eigen::Vector3d axis = T.linear().col(2);
  const double tilt = std::acos(std::clamp(-axis.z() / axis.norm(), -1.0, 1.0));
  const double altitude = T.translation().z() - params_.texture.floor_z_m;
  if (tilt > params_.texture.max_tilt_rad)
  {
    skip(&feature_counts_, "tilt");
    return;
  }
  if (altitude < params_.texture.min_altitude_m || altitude > params_.texture.max_altitude_m)
  {
    skip(&feature_counts_, "altitude");
    return;
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::size_t> changed;
  try
  {
    changed = features_.update(castToFloor(*camera_, T, frame, params_.features.floor_z_m), layout);
  }
  catch (const std::invalid_argument& e)
  {
    ROS_WARN_THROTTLE_NAMED(5.0, kLogger, "frame_features refused: %s", e.what());
    skip(&feature_counts_, "descriptor_mismatch");
    return;
  }
  ++feature_counts_.used;
  addTime(msSince(t0), &feature_counts_.ms_sum, &feature_counts_.ms_max);
  if (!changed.empty())
  {
    std_msgs::Header h;
    h.stamp = msg->header.stamp;
    h.frame_id = params_.map_frame;
    cells_pub_.publish(ros_conversions::toMsg(features_, &changed, h));
    features_dirty_ = true;
    snapshot_dirty_ = true;
  }
}

void MapperRos::onSonar(const sensor_msgs::RangeConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(mutex_);
  track(&sonar_counts_, msg->header.seq);
  if (!mapping_)
    return;
  std::string reason;
  Eigen::Isometry3d T;
  if (!poseAt(msg->header.frame_id, msg->header.stamp, &T, &reason))
  {
    skip(&sonar_counts_, reason);
    return;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const RangeSkip s = elevation_.insertRange(T, msg->range, msg->field_of_view, msg->min_range, msg->max_range);
  if (s != RangeSkip::kNone)
  {
    skip(&sonar_counts_, toString(s));
    return;
  }
  ++sonar_counts_.used;
  addTime(msSince(t0), &sonar_counts_.ms_sum, &sonar_counts_.ms_max);
  elevation_dirty_ = true;
}

void MapperRos::onPublishTimer(const ros::TimerEvent&)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (snapshot_dirty_ && (ros::WallTime::now() - last_snapshot_).toSec() >= params_.snapshot_period_s)
    publishSnapshot();
  if (texture_dirty_)
    publishTexture();
  if (features_dirty_)
    publishFeatures();
  if (elevation_dirty_)
    publishElevation();
  updater_.update();
}

void MapperRos::publishSnapshot()
{
  std_msgs::Header h;
  h.stamp = ros::Time::now();
  h.frame_id = params_.map_frame;
  snapshot_pub_.publish(ros_conversions::toMsg(features_, nullptr, h));
  snapshot_dirty_ = false;
  last_snapshot_ = ros::WallTime::now();
}

void MapperRos::publishTexture()
{
  const bool image = texture_pub_.getNumSubscribers() > 0;
  const bool cloud = texture_cloud_pub_.getNumSubscribers() > 0;
  if (!image && !cloud)
    return;
  texture_dirty_ = false;
  const ros::Time now = ros::Time::now();
  if (image && !texture_.empty())
  {
    Eigen::Vector2d origin;
    cv::Mat m = texture_.mosaic(&origin);
    const double scale = static_cast<double>(params_.texture_image_max_px) / std::max(m.cols, m.rows);
    if (scale < 1.0)
      cv::resize(m, m, cv::Size(), scale, scale, cv::INTER_AREA);
    std_msgs::Header h;
    h.stamp = now;
    h.frame_id = params_.map_frame;
    texture_pub_.publish(cv_bridge::CvImage(h, sensor_msgs::image_encodings::RGBA8, m).toImageMsg());
  }
  if (cloud)
  {
    std::vector<Eigen::Vector2d> p;
    std::vector<cv::Vec3b> rgb;
    const int step =
        std::max(1, static_cast<int>(std::lround(params_.texture_cloud_step_m / params_.texture.resolution_m_per_px)));
    texture_.samplePoints(step, &p, &rgb);
    auto msg = boost::make_shared<sensor_msgs::PointCloud2>();
    msg->header.stamp = now;
    msg->header.frame_id = params_.map_frame;
    sensor_msgs::PointCloud2Modifier mod(*msg);
    mod.setPointCloud2FieldsByString(2, "xyz", "rgb");
    mod.resize(p.size());
    sensor_msgs::PointCloud2Iterator<float> x(*msg, "x"), y(*msg, "y"), z(*msg, "z");
    sensor_msgs::PointCloud2Iterator<uint8_t> r(*msg, "r"), g(*msg, "g"), b(*msg, "b");
    const double floor = params_.texture.floor_z_m, res = params_.elevation.resolution_m;
    for (std::size_t i = 0; i < p.size(); ++i, ++x, ++y, ++z, ++r, ++g, ++b)
    {
      double h = floor;
      // The textured relief: the texture drawn at the elevation layer's height (a box top at its
      // height); within one voxel of the floor it stays on the floor.
      if (elevation_.surfaceHeight(p[i], &h) && h < floor + res)
        h = floor;
      *x = static_cast<float>(p[i].x());
      *y = static_cast<float>(p[i].y());
      *z = static_cast<float>(h);
      *r = rgb[i][0];
      *g = rgb[i][1];
      *b = rgb[i][2];
    }
    texture_cloud_pub_.publish(msg);
  }
}

void MapperRos::publishFeatures()
{
  if (features_cloud_pub_.getNumSubscribers() == 0)
    return;
  features_dirty_ = false;
  auto msg = boost::make_shared<sensor_msgs::PointCloud2>();
  msg->header.stamp = ros::Time::now();
  msg->header.frame_id = params_.map_frame;
  sensor_msgs::PointCloud2Modifier mod(*msg);
  mod.setPointCloud2Fields(4, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32, "z",
                           1, sensor_msgs::PointField::FLOAT32, "intensity", 1, sensor_msgs::PointField::FLOAT32);
  mod.resize(features_.size());
  sensor_msgs::PointCloud2Iterator<float> x(*msg, "x"), y(*msg, "y"), z(*msg, "z"), in(*msg, "intensity");
  for (const FeatureCell& c : features_.cells())
  {
    double h = params_.features.floor_z_m;
    elevation_.surfaceHeight(c.p_world_m, &h);
    *x = static_cast<float>(c.p_world_m.x());
    *y = static_cast<float>(c.p_world_m.y());
    *z = static_cast<float>(std::max(h, params_.features.floor_z_m) + 0.005);
    *in = c.response;
    ++x, ++y, ++z, ++in;
  }
  features_cloud_pub_.publish(msg);
}

void MapperRos::publishElevation()
{
  const bool markers = markers_pub_.getNumSubscribers() > 0;
  const bool cloud = elevation_cloud_pub_.getNumSubscribers() > 0;
  if (!markers && !cloud)
    return;
  elevation_dirty_ = false;
  const std::vector<Voxel> voxels = elevation_.occupiedVoxels();
  const ros::Time now = ros::Time::now();
  if (markers)
  {
    double zmin = 0.0, zmax = 0.5;
    for (const Voxel& v : voxels)
    {
      zmin = std::min(zmin, v.centre_m.z());
      zmax = std::max(zmax, v.centre_m.z());
    }
    // One CUBE_LIST per voxel size (octomap_server: one per depth), coloured by height; the voxels
    // of the floor itself (within one voxel of floor_z_m) go into their own translucent list, so
    // that they do not hide the textured floor.
    const double floor = params_.texture.floor_z_m, res = params_.elevation.resolution_m;
    std::map<double, visualization_msgs::Marker> by_size;
    visualization_msgs::Marker floor_marker;
    for (const Voxel& v : voxels)
    {
      geometry_msgs::Point p;
      p.x = v.centre_m.x();
      p.y = v.centre_m.y();
      p.z = v.centre_m.z();
      if (v.size_m <= res + 1e-9 && std::abs(v.centre_m.z() - floor) <= res)
      {
        floor_marker.points.push_back(p);
        continue;
      }
      visualization_msgs::Marker& m = by_size[v.size_m];
      m.points.push_back(p);
      m.colors.push_back(heightColor((v.centre_m.z() - zmin) / std::max(1e-6, zmax - zmin)));
    }
    visualization_msgs::MarkerArray array;
    visualization_msgs::Marker clear;
    clear.action = visualization_msgs::Marker::DELETEALL;
    array.markers.push_back(clear);
    auto finish = [&](visualization_msgs::Marker& m, const std::string& ns, int id, double size)
    {
      m.header.stamp = now;
      m.header.frame_id = params_.map_frame;
      m.ns = ns;
      m.id = id;
      m.type = visualization_msgs::Marker::CUBE_LIST;
      m.action = visualization_msgs::Marker::ADD;
      m.pose.orientation.w = 1.0;
      m.scale.x = m.scale.y = m.scale.z = size;
      array.markers.push_back(m);
    };
    int id = 0;
    for (auto& kv : by_size)
    {
      kv.second.color.a = 1.0;
      finish(kv.second, "elevation", id++, kv.first);
    }
    if (!floor_marker.points.empty())
    {
      floor_marker.color.r = floor_marker.color.g = floor_marker.color.b = 0.6f;
      floor_marker.color.a = 0.15f;
      finish(floor_marker, "elevation_floor", 0, res);
    }
    markers_pub_.publish(array);
  }
  if (cloud)
  {
    auto msg = boost::make_shared<sensor_msgs::PointCloud2>();
    msg->header.stamp = now;
    msg->header.frame_id = params_.map_frame;
    sensor_msgs::PointCloud2Modifier mod(*msg);
    mod.setPointCloud2FieldsByString(1, "xyz");
    mod.resize(voxels.size());
    sensor_msgs::PointCloud2Iterator<float> x(*msg, "x"), y(*msg, "y"), z(*msg, "z");
    for (const Voxel& v : voxels)
    {
      *x = static_cast<float>(v.centre_m.x());
      *y = static_cast<float>(v.centre_m.y());
      *z = static_cast<float>(v.centre_m.z());
      ++x, ++y, ++z;
    }
    elevation_cloud_pub_.publish(msg);
  }
}

bool MapperRos::onSetMapping(ardrone_msgs::SetMapping::Request& req, ardrone_msgs::SetMapping::Response& res)
{
  std::lock_guard<std::mutex> lock(mutex_);
  mapping_ = req.enable;
  res.success = true;
  res.message = std::string("mapping ") + (mapping_ ? "on" : "off") + ": " + std::to_string(features_.size()) +
                " cells, " + std::to_string(texture_.tileCount()) + " tiles";
  ROS_INFO_NAMED(kLogger, "%s", res.message.c_str());
  if (!mapping_)
    publishSnapshot();
  return true;
}

std::string MapperRos::save(const std::string& dir)
{
  saveMapDirectory(dir, texture_, features_, elevation_);
  writeFileAtomically(dir + "/stats.yaml",
                      [](const std::string& t) { return std::vector<std::uint8_t>(t.begin(), t.end()); }(statsYaml()));
  return "saved " + dir + ": " + std::to_string(features_.size()) + " cells, " + std::to_string(texture_.tileCount()) +
         " texture tiles, " + std::to_string(elevation_.leafCount()) + " elevation leaves";
}

bool MapperRos::onSave(ardrone_msgs::SaveMap::Request& req, ardrone_msgs::SaveMap::Response& res)
{
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string dir = req.directory.empty() ? params_.save_dir : req.directory;
  if (dir.empty())
  {
    res.success = false;
    res.message = "no directory given and mapper/save_dir is empty";
    return true;
  }
  try
  {
    res.message = save(dir);
    res.success = true;
    ROS_INFO_NAMED(kLogger, "%s", res.message.c_str());
  }
  catch (const MapIoError& e)
  {
    res.success = false;
    res.message = e.what();
    ROS_ERROR_NAMED(kLogger, "save failed: %s", e.what());
  }
  return true;
}

bool MapperRos::onLoad(ardrone_msgs::LoadMap::Request& req, ardrone_msgs::LoadMap::Response& res)
{
  std::lock_guard<std::mutex> lock(mutex_);
  try
  {
    res.message =
        "loaded " + req.directory + ": " + loadMapDirectory(req.directory, &texture_, &features_, &elevation_);
    res.success = true;
    texture_dirty_ = features_dirty_ = elevation_dirty_ = true;
    publishSnapshot();
    ROS_INFO_NAMED(kLogger, "%s", res.message.c_str());
  }
  catch (const MapIoError& e)
  {
    res.success = false;
    res.message = std::string(e.what()) + " (the maps in memory are kept)";
    ROS_ERROR_NAMED(kLogger, "load refused: %s", res.message.c_str());
  }
  return true;
}

void MapperRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
{
  auto add = [&status](const std::string& prefix, const Counters& c)
  {
    status.add(prefix + "received", c.received);
    status.add(prefix + "dropped_before_callback", c.dropped);
    status.add(prefix + "used", c.used);
    std::uint64_t skipped = 0;
    for (const auto& kv : c.skipped)
    {
      status.add(prefix + "skipped_" + kv.first, kv.second);
      skipped += kv.second;
    }
    status.add(prefix + "skipped", skipped);
    status.add(prefix + "mean_ms", c.used ? c.ms_sum / c.used : 0.0);
    status.add(prefix + "max_ms", c.ms_max);
  };
  status.add("mapping", mapping_);
  add("frames_", texture_counts_);
  add("feature_frames_", feature_counts_);
  add("sonar_", sonar_counts_);
  // The pipeline's common keys (collected by ardrone_tools' run_supervisor into run_summary.json):
  // camera frames never received (the larger of the images' and the feature frames' seq gaps), and
  // frames skipped because the EKF's tf had already forgotten their stamp.
  auto count = [](const Counters& c, const std::string& key)
  {
    const auto it = c.skipped.find(key);
    return it == c.skipped.end() ? std::uint64_t{0} : it->second;
  };
  status.add("frames_dropped", std::max(texture_counts_.dropped, feature_counts_.dropped));
  status.add("frames_late", count(texture_counts_, "no_pose_too_old") + count(feature_counts_, "no_pose_too_old"));
  status.add("cells", features_.size());
  status.add("tiles", texture_.tileCount());
  status.add("elevation_leaves", elevation_.leafCount());
  status.add("memory_texture_bytes", texture_.memoryBytes());
  status.add("memory_features_bytes", features_.memoryBytes());
  status.add("memory_elevation_bytes", elevation_.memoryBytes());
  if (!camera_)
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no camera_info yet");
  else
    status.summaryf(diagnostic_msgs::DiagnosticStatus::OK, "mapping %s: %zu cells, %zu tiles", mapping_ ? "on" : "off",
                    features_.size(), texture_.tileCount());
}

}  // namespace visual_map
