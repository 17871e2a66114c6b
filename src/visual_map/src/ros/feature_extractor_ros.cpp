#include "visual_map/ros/feature_extractor_ros.h"

#include <chrono>
#include <cstdio>
#include <string>

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>
#include <opencv2/imgcodecs.hpp>

#include "ardrone_common/ros/param_reader.h"
#include "visual_map/ros/conversions.h"

namespace visual_map
{
namespace
{
constexpr char kLogger[] = "feature_extractor";
}

FeatureExtractorRos::FeatureExtractorRos(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh), private_nh_(private_nh), it_(nh)
{
  ardrone_common::ParamSchema schema("feature_extractor parameters");
  declareParams(schema, params_);
  ardrone_common::readParams(schema, private_nh_);
  params_.validate();
  extractor_ = std::make_unique<FeatureExtractor>(params_.extractor);
  if (!params_.mask_file.empty())
  {
    const cv::Mat mask = cv::imread(params_.mask_file, cv::IMREAD_GRAYSCALE);
    if (mask.empty())
      throw std::invalid_argument("mask_file '" + params_.mask_file + "' cannot be read as an image");
    extractor_->setMask(mask);
  }
  features_pub_ = nh_.advertise<ardrone_msgs::FrameFeatures>("visual_map/frame_features", 10);
  image_sub_ = it_.subscribe("ardrone/bottom/image_raw", 10, &FeatureExtractorRos::onImage, this);
  updater_.setHardwareID("visual_map");
  updater_.add("feature_extractor", this, &FeatureExtractorRos::diagnose);
  diag_timer_ = nh_.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { updater_.update(); });
  ROS_INFO_NAMED(kLogger,
                 "feature_extractor: %s, budget %d keypoints, SIFT threshold %g for %d-pixel frames (x sqrt(pixels / "
                 "%d) at other sizes, 0 = not scaled)",
                 params_.detector.c_str(), params_.extractor.max_keypoints, params_.extractor.sift_contrast_threshold,
                 params_.extractor.sift_contrast_reference_pixels, params_.extractor.sift_contrast_reference_pixels);
}

FeatureExtractorRos::~FeatureExtractorRos()
{
  // At shutdown rosconsole may already be gone: the counters go to stderr.
  std::fprintf(stderr, "feature_extractor: %lu frames, %lu refused, %lu lost before the callback, %.2f ms mean\n",
               static_cast<unsigned long>(frames_), static_cast<unsigned long>(refused_),  // NOLINT
               static_cast<unsigned long>(dropped_), frames_ ? ms_sum_ / frames_ : 0.0);   // NOLINT
}

void FeatureExtractorRos::onImage(const sensor_msgs::ImageConstPtr& msg)
{
  if (frames_ + refused_ > 0 && msg->header.seq > last_seq_ + 1)
    dropped_ += msg->header.seq - last_seq_ - 1;
  last_seq_ = msg->header.seq;
  cv_bridge::CvImageConstPtr image;
  try
  {
    image = cv_bridge::toCvShare(msg);
  }
  catch (const cv_bridge::Exception& e)
  {
    ++refused_;
    ROS_WARN_THROTTLE_NAMED(5.0, kLogger, "image refused: %s", e.what());
    return;
  }
  const bool bgr = msg->encoding == sensor_msgs::image_encodings::BGR8;
  const auto t0 = std::chrono::steady_clock::now();
  FrameFeatureSet out;
  const ExtractStatus status = extractor_->extract(image->image, &out, bgr);
  last_size_ = image->image.size();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (status != ExtractStatus::kOk)
  {
    ++refused_;
    ROS_WARN_THROTTLE_NAMED(5.0, kLogger, "image (%s, %ux%u) refused: %s", msg->encoding.c_str(), msg->width,
                            msg->height, toString(status));
    return;
  }
  ++frames_;
  keypoints_ += out.keypoints.size();
  ms_sum_ += ms;
  ms_max_ = std::max(ms_max_, ms);
  features_pub_.publish(ros_conversions::toMsg(out, msg->header, image->image.cols, image->image.rows));
}

void FeatureExtractorRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
{
  status.add("detector", params_.detector);
  status.add("frames", frames_);
  status.add("refused", refused_);
  status.add("dropped_before_callback", dropped_);
  // The pipeline's common keys (collected by ardrone_tools' run_supervisor into run_summary.json).
  status.add("frames_dropped", dropped_);
  status.add("frames_late", 0);
  if (params_.extractor.type == DetectorType::kSift && !last_size_.empty())
    status.add("sift_contrast_threshold", extractor_->siftContrastThreshold(last_size_));
  status.add("mean_keypoints", frames_ ? static_cast<double>(keypoints_) / frames_ : 0.0);
  status.add("mean_ms", frames_ ? ms_sum_ / frames_ : 0.0);
  status.add("max_ms", ms_max_);
  if (frames_ == 0)
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no frame yet");
  else
    status.summaryf(diagnostic_msgs::DiagnosticStatus::OK, "%lu frames, %lu refused",
                    static_cast<unsigned long>(frames_), static_cast<unsigned long>(refused_));  // NOLINT
}

}  // namespace visual_map
