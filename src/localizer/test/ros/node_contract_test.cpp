// rostest of localizer_node's contract: this test plays the feature extractor, the mapper, the
// camera driver and the EKF (tf map -> base_link at each frame's stamp) with frames rendered from
// a drawn floor, and checks /localizer/pose, /localizer/result, /localizer/matches,
// /localizer/debug_image and /diagnostics. The tests run in order (gtest keeps declaration order).
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <ardrone_msgs/FeatureCells.h>
#include <ardrone_msgs/FrameFeatures.h>
#include <ardrone_msgs/LocalizationResult.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include "synthetic_floor.h"

namespace
{
using localizer::synthetic::DronePose;
namespace synthetic = localizer::synthetic;

constexpr int kWidth = 176;
constexpr int kHeight = 144;

double yawOf(const geometry_msgs::Quaternion& q)
{
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child,
                                          const Eigen::Isometry3d& T, const ros::Time& stamp)
{
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = T.translation().x();
  t.transform.translation.y = T.translation().y();
  t.transform.translation.z = T.translation().z();
  const Eigen::Quaterniond q(T.linear());
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  t.transform.rotation.w = q.w();
  return t;
}

class Harness
{
public:
  Harness()
  {
    floor_ = synthetic::Floor::generate(Eigen::Vector2d(-2.0, -2.0), Eigen::Vector2d(2.0, 2.0), 0.004, 21);
    renderer_ = std::make_unique<synthetic::Renderer>(floor_, synthetic::intrinsics(kWidth, kHeight));
    localizer::Localizer caster{localizer::LocalizerParams()};
    std::string why;
    caster.setCamera(synthetic::intrinsics(kWidth, kHeight), visual_map::defaultBottomCameraMount(), &why);
    synthetic::buildMap(&map_, *renderer_, caster, Eigen::Vector2d(-1.2, -1.2), Eigen::Vector2d(1.2, 1.2), 0.4, 0.8,
                        synthetic::Detector::kSift);

    features_pub_ = nh_.advertise<ardrone_msgs::FrameFeatures>("/visual_map/frame_features", 10);
    cells_pub_ = nh_.advertise<ardrone_msgs::FeatureCells>("/visual_map/feature_cells", 1, true);
    info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("/ardrone/bottom/camera_info", 1, true);
    result_sub_ = nh_.subscribe("/localizer/result", 50, &Harness::onResult, this);
    pose_sub_ = nh_.subscribe("/localizer/pose", 50, &Harness::onPose, this);
    markers_sub_ = nh_.subscribe("/localizer/matches", 5, &Harness::onMarkers, this);
    image_sub_ = nh_.subscribe("/localizer/debug_image", 5, &Harness::onImage, this);
    diag_sub_ = nh_.subscribe("/diagnostics", 20, &Harness::onDiagnostics, this);
    static_tf_.sendTransform(
        transform("base_link", "bottom_camera", visual_map::defaultBottomCameraMount(), ros::Time::now()));
  }

  bool waitFor(const std::function<bool()>& done, double timeout_s)
  {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (ros::ok() && ros::WallTime::now() < end)
    {
      ros::spinOnce();
      if (done())
      {
        return true;
      }
      ros::WallDuration(0.01).sleep();
    }
    return false;
  }

  bool connected()
  {
    return waitFor([this] { return features_pub_.getNumSubscribers() > 0 && result_sub_.getNumPublishers() > 0; },
                   30.0);
  }

  void publishCameraInfo()
  {
    const visual_map::CameraIntrinsics in = synthetic::intrinsics(kWidth, kHeight);
    sensor_msgs::CameraInfo info;
    info.header.frame_id = "bottom_camera";
    info.width = kWidth;
    info.height = kHeight;
    info.distortion_model = "plumb_bob";
    info.D = {0.0, 0.0, 0.0, 0.0, 0.0};
    info.K = {in.fx, 0.0, in.cx, 0.0, in.fy, in.cy, 0.0, 0.0, 1.0};
    info_pub_.publish(info);
  }

  void publishCells()
  {
    ardrone_msgs::FeatureCells msg;
    msg.header.stamp = ros::Time::now();
    msg.header.frame_id = "map";
    msg.cell_size = 0.1;
    msg.descriptor_type = "SIFT";
    msg.descriptor_format = ardrone_msgs::FeatureCells::FORMAT_FLOAT32;
    msg.descriptor_length = static_cast<uint32_t>(map_.descriptorLength());
    for (std::size_t i = 0; i < map_.size(); ++i)
    {
      const Eigen::Vector2d& p = map_.positions()[i];
      msg.cell_x.push_back(static_cast<int>(std::floor(p.x() / 0.1 + 0.5)));
      msg.cell_y.push_back(static_cast<int>(std::floor(p.y() / 0.1 + 0.5)));
      msg.x.push_back(static_cast<float>(p.x()));
      msg.y.push_back(static_cast<float>(p.y()));
      msg.response.push_back(1.0F);
    }
    const cv::Mat& d = map_.descriptors();
    msg.descriptor_data.resize(d.total() * d.elemSize());
    std::memcpy(msg.descriptor_data.data(), d.data, msg.descriptor_data.size());
    cells_pub_.publish(msg);
  }

  // The EKF's pose at `stamp` on tf, then the frame seen from `truth`.
  ros::Time publishFrame(const DronePose& truth, const DronePose& estimate, ros::Time stamp = ros::Time())
  {
    if (stamp.isZero())
    {
      stamp = ros::Time::now();
    }
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = estimate.p_m;
    T.linear() = visual_map::rotationFromRpy(estimate.roll_rad, estimate.pitch_rad, estimate.yaw_rad);
    tf_.sendTransform(transform("map", "base_link", T, stamp));
    const synthetic::Features f = synthetic::extract(renderer_->render(truth), synthetic::Detector::kSift);
    ardrone_msgs::FrameFeatures msg;
    msg.header.stamp = stamp;
    msg.header.frame_id = "bottom_camera";
    msg.image_width = kWidth;
    msg.image_height = kHeight;
    msg.descriptor_type = "SIFT";
    msg.descriptor_format = ardrone_msgs::FrameFeatures::FORMAT_FLOAT32;
    msg.descriptor_length = 128;
    for (std::size_t i = 0; i < f.px.size(); ++i)
    {
      msg.x.push_back(static_cast<float>(f.px[i].x()));
      msg.y.push_back(static_cast<float>(f.px[i].y()));
      msg.size.push_back(4.0F);
      msg.angle.push_back(-1.0F);
      msg.response.push_back(f.response[i]);
      msg.octave.push_back(0);
    }
    msg.descriptor_data.resize(f.descriptors.total() * f.descriptors.elemSize());
    std::memcpy(msg.descriptor_data.data(), f.descriptors.data, msg.descriptor_data.size());
    last_frame_ = msg;
    features_pub_.publish(msg);
    return stamp;
  }

  const ardrone_msgs::LocalizationResult* resultAt(const ros::Time& stamp)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& r : results_)
    {
      if (r.header.stamp == stamp)
      {
        results_copy_ = r;
        return &results_copy_;
      }
    }
    return nullptr;
  }
  const geometry_msgs::PoseWithCovarianceStamped* poseAt(const ros::Time& stamp)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& p : poses_)
    {
      if (p.header.stamp == stamp)
      {
        pose_copy_ = p;
        return &pose_copy_;
      }
    }
    return nullptr;
  }

  ros::NodeHandle nh_;
  synthetic::Floor floor_;
  std::unique_ptr<synthetic::Renderer> renderer_;
  localizer::FeatureMap map_;
  ros::Publisher features_pub_;
  ros::Publisher cells_pub_;
  ros::Publisher info_pub_;
  ros::Subscriber result_sub_;
  ros::Subscriber pose_sub_;
  ros::Subscriber markers_sub_;
  ros::Subscriber image_sub_;
  ros::Subscriber diag_sub_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  tf2_ros::TransformBroadcaster tf_;
  ardrone_msgs::FrameFeatures last_frame_;

  std::mutex mutex_;
  std::vector<ardrone_msgs::LocalizationResult> results_;
  std::vector<geometry_msgs::PoseWithCovarianceStamped> poses_;
  visualization_msgs::MarkerArray markers_;
  sensor_msgs::Image image_;
  bool have_markers_ = false;
  bool have_image_ = false;
  diagnostic_msgs::DiagnosticStatus diag_;
  bool have_diag_ = false;
  ardrone_msgs::LocalizationResult results_copy_;
  geometry_msgs::PoseWithCovarianceStamped pose_copy_;

private:
  void onResult(const ardrone_msgs::LocalizationResult::ConstPtr& m)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    results_.push_back(*m);
  }
  void onPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    poses_.push_back(*m);
  }
  void onMarkers(const visualization_msgs::MarkerArray::ConstPtr& m)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    markers_ = *m;
    have_markers_ = true;
  }
  void onImage(const sensor_msgs::Image::ConstPtr& m)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    image_ = *m;
    have_image_ = true;
  }
  void onDiagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& m)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& s : m->status)
    {
      if (s.name.find("localizer") != std::string::npos)
      {
        diag_ = s;
        have_diag_ = true;
      }
    }
  }
};

Harness* h = nullptr;

DronePose truth()
{
  DronePose t;
  t.p_m = Eigen::Vector3d(0.1, -0.2, 0.8);
  t.roll_rad = 0.02;
  t.pitch_rad = -0.01;
  t.yaw_rad = -0.3;
  return t;
}

DronePose offset(const DronePose& t)
{
  DronePose e = t;
  e.p_m.x() += 0.30;
  e.p_m.y() -= 0.20;
  e.yaw_rad += 5.0 * M_PI / 180.0;
  return e;
}

TEST(LocalizerNode, FramesBeforeCameraInfoAreRefused)
{
  ASSERT_TRUE(h->connected());
  const ros::Time stamp = h->publishFrame(truth(), offset(truth()));
  ASSERT_TRUE(h->waitFor([&] { return h->resultAt(stamp) != nullptr; }, 10.0));
  const ardrone_msgs::LocalizationResult r = *h->resultAt(stamp);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.status.rfind("no camera_info", 0), 0u) << r.status;
  EXPECT_EQ(r.mode, "refined");
  EXPECT_EQ(h->poseAt(stamp), nullptr);
}

TEST(LocalizerNode, FixAtTheFrameStampWithACovarianceFromTheFit)
{
  h->publishCameraInfo();
  h->publishCells();
  ros::WallDuration(0.5).sleep();
  ros::spinOnce();
  // The node's covariance comes from its default (no odometry here): 0.3 m, 0.05 rad.
  ros::Time stamp;
  bool fixed = false;
  for (int attempt = 0; attempt < 5 && !fixed; ++attempt)
  {
    stamp = h->publishFrame(truth(), offset(truth()));
    fixed = h->waitFor([&] { return h->poseAt(stamp) != nullptr; }, 5.0);
  }
  ASSERT_TRUE(fixed) << (h->resultAt(stamp) ? h->resultAt(stamp)->status : "no result");
  const geometry_msgs::PoseWithCovarianceStamped p = *h->poseAt(stamp);
  const DronePose t = truth();
  EXPECT_EQ(p.header.frame_id, "map");
  EXPECT_NEAR(p.pose.pose.position.x, t.p_m.x(), 0.005);
  EXPECT_NEAR(p.pose.pose.position.y, t.p_m.y(), 0.005);
  EXPECT_NEAR(p.pose.pose.position.z, t.p_m.z(), 1e-6);  // the estimate's altitude, not measured
  EXPECT_NEAR(yawOf(p.pose.pose.orientation), t.yaw_rad, 0.2 * M_PI / 180.0);
  const auto& c = p.pose.covariance;
  EXPECT_GT(c[0], 0.0);
  EXPECT_LT(c[0], 0.02 * 0.02);
  EXPECT_GT(c[7], 0.0);
  EXPECT_LT(c[35], 0.01);
  EXPECT_GE(c[14], 1e3);  // z, roll, pitch: not measured
  EXPECT_GE(c[21], 1e3);
  EXPECT_GE(c[28], 1e3);

  ASSERT_TRUE(h->waitFor([&] { return h->resultAt(stamp) != nullptr; }, 5.0));
  const ardrone_msgs::LocalizationResult r = *h->resultAt(stamp);
  EXPECT_TRUE(r.success) << r.status;
  EXPECT_FALSE(r.lost);
  EXPECT_GT(r.inliers, 10u);
  EXPECT_GT(r.map_features, r.inliers);
  EXPECT_TRUE(r.yaw_corrected);
  EXPECT_NEAR(r.translation.x, -0.30, 0.03);
  EXPECT_NEAR(r.translation.y, 0.20, 0.03);
  EXPECT_NEAR(r.estimated.x, t.p_m.x() + 0.30, 1e-6);
  EXPECT_NEAR(r.corrected.x, p.pose.pose.position.x, 1e-9);
  EXPECT_GE(r.latency, 0.0);
}

TEST(LocalizerNode, MatchesAndDebugImageForViewers)
{
  ASSERT_TRUE(
      h->waitFor([] { return h->markers_sub_.getNumPublishers() > 0 && h->image_sub_.getNumPublishers() > 0; }, 10.0));
  ros::WallDuration(0.3).sleep();
  const ros::Time stamp = h->publishFrame(truth(), offset(truth()));
  ASSERT_TRUE(h->waitFor(
      [&]
      {
        std::lock_guard<std::mutex> lock(h->mutex_);
        return h->have_markers_ && h->have_image_ && h->image_.header.stamp == stamp;
      },
      10.0));
  std::lock_guard<std::mutex> lock(h->mutex_);
  std::size_t inlier_points = 0;
  bool window = false;
  for (const auto& m : h->markers_.markers)
  {
    EXPECT_EQ(m.header.frame_id, "map");
    if (m.ns == "inliers")
    {
      inlier_points = m.points.size();
      EXPECT_GT(m.color.g, 0.5);
    }
    if (m.ns == "window")
    {
      window = m.points.size() == 5;
    }
  }
  EXPECT_GT(inlier_points, 20u);
  EXPECT_EQ(inlier_points % 2, 0u);  // frame end, map end
  EXPECT_TRUE(window);
  EXPECT_EQ(h->image_.width, static_cast<uint32_t>(kWidth));
  EXPECT_EQ(h->image_.height, static_cast<uint32_t>(kHeight));
  EXPECT_EQ(h->image_.encoding, "bgr8");
}

TEST(LocalizerNode, BadFramesGetAClearStatusAndNoFix)
{
  // Out of order: older than the last frame, with tf there.
  const ros::Time newest = h->publishFrame(truth(), offset(truth()));
  ASSERT_TRUE(h->waitFor([&] { return h->resultAt(newest) != nullptr; }, 5.0));
  const ros::Time old = newest - ros::Duration(0.5);
  h->publishFrame(truth(), offset(truth()), old);
  ASSERT_TRUE(h->waitFor([&] { return h->resultAt(old) != nullptr; }, 5.0));
  EXPECT_FALSE(h->resultAt(old)->success);
  EXPECT_EQ(h->resultAt(old)->status.rfind("frame out of order", 0), 0u) << h->resultAt(old)->status;
  EXPECT_EQ(h->poseAt(old), nullptr);

  // Descriptor bytes that do not make 128 floats per keypoint.
  ardrone_msgs::FrameFeatures bad = h->last_frame_;
  bad.header.stamp = ros::Time::now();
  bad.descriptor_data.pop_back();
  h->features_pub_.publish(bad);
  ASSERT_TRUE(h->waitFor([&] { return h->resultAt(bad.header.stamp) != nullptr; }, 5.0));
  EXPECT_EQ(h->resultAt(bad.header.stamp)->status.rfind("bad frame", 0), 0u) << h->resultAt(bad.header.stamp)->status;

  // No EKF pose at the stamp (tf far in the future of what was sent).
  ardrone_msgs::FrameFeatures no_tf = h->last_frame_;
  no_tf.header.stamp = ros::Time::now() + ros::Duration(30.0);
  h->features_pub_.publish(no_tf);
  ASSERT_TRUE(h->waitFor([&] { return h->resultAt(no_tf.header.stamp) != nullptr; }, 5.0));
  EXPECT_EQ(h->resultAt(no_tf.header.stamp)->status.rfind("bad pose", 0), 0u)
      << h->resultAt(no_tf.header.stamp)->status;
  EXPECT_EQ(h->poseAt(no_tf.header.stamp), nullptr);
}

TEST(LocalizerNode, LostAndFoundOnResultAndDiagnostics)
{
  // The estimate 1.5 m and 0.4 rad off: three failed frames (lost_after_failures: 3), then the
  // whole-map search relocalizes.
  DronePose far = truth();
  far.p_m.x() += 1.5;
  far.p_m.y() += 0.6;
  far.yaw_rad += 0.4;
  bool lost = false;
  bool relocalized = false;
  ros::Time stamp;
  for (int i = 0; i < 8 && !relocalized; ++i)
  {
    stamp = h->publishFrame(truth(), far);
    ASSERT_TRUE(h->waitFor([&] { return h->resultAt(stamp) != nullptr; }, 5.0));
    const ardrone_msgs::LocalizationResult r = *h->resultAt(stamp);
    lost = lost || r.lost;
    relocalized = r.success && r.relocalized;
    ros::WallDuration(0.05).sleep();
  }
  EXPECT_TRUE(lost);
  ASSERT_TRUE(relocalized);
  const ardrone_msgs::LocalizationResult r = *h->resultAt(stamp);
  EXPECT_TRUE(r.lost);  // the estimate has not taken the fix yet
  EXPECT_NEAR(r.corrected.x, truth().p_m.x(), 0.02);
  EXPECT_NEAR(r.corrected.y, truth().p_m.y(), 0.02);
  ASSERT_NE(h->poseAt(stamp), nullptr);

  ASSERT_TRUE(h->waitFor(
      [&]
      {
        std::lock_guard<std::mutex> lock(h->mutex_);
        return h->have_diag_ && h->diag_.message.find("lost") != std::string::npos;
      },
      5.0));

  // The EKF takes the fix: the estimate is right again, the localizer is found.
  const ros::Time back = h->publishFrame(truth(), truth());
  ASSERT_TRUE(h->waitFor([&] { return h->resultAt(back) != nullptr; }, 5.0));
  EXPECT_TRUE(h->resultAt(back)->success) << h->resultAt(back)->status;
  EXPECT_TRUE(h->resultAt(back)->found);
  EXPECT_FALSE(h->resultAt(back)->lost);
  ASSERT_TRUE(h->waitFor(
      [&]
      {
        std::lock_guard<std::mutex> lock(h->mutex_);
        bool lost_false = false;
        for (const auto& kv : h->diag_.values)
        {
          lost_false = lost_false || (kv.key == "lost" && kv.value == "false");
        }
        return h->have_diag_ && lost_false && h->diag_.level == diagnostic_msgs::DiagnosticStatus::OK;
      },
      5.0));
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "localizer_node_contract_test");
  cv::setNumThreads(1);
  Harness harness;
  h = &harness;
  return RUN_ALL_TESTS();
}
