#include "visual_map/feature_extractor.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

namespace visual_map
{
const char* toString(DetectorType type)
{
  switch (type)
  {
    case DetectorType::kSift:
      return "SIFT";
    case DetectorType::kOrb:
      return "ORB";
    case DetectorType::kAkaze:
      return "AKAZE";
  }
  return "unknown";
}

DetectorType detectorTypeFromString(const std::string& name)
{
  std::string upper = name;
  std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char c) { return std::toupper(c); });
  if (upper == "SIFT")
    return DetectorType::kSift;
  if (upper == "ORB")
    return DetectorType::kOrb;
  if (upper == "AKAZE")
    return DetectorType::kAkaze;
  throw std::invalid_argument("detector '" + name + "' is not one of SIFT, ORB, AKAZE (SURF is not available)");
}

const char* toString(ExtractStatus status)
{
  switch (status)
  {
    case ExtractStatus::kOk:
      return "ok";
    case ExtractStatus::kEmptyImage:
      return "empty image";
    case ExtractStatus::kBadEncoding:
      return "image is not 8-bit mono, RGB or RGBA";
    case ExtractStatus::kMaskMismatch:
      return "region-of-interest mask size differs from the image";
  }
  return "unknown";
}

void ExtractorParams::validate() const
{
  if (max_keypoints <= 0)
    throw std::invalid_argument("max_keypoints must be > 0, got " + std::to_string(max_keypoints));
  if (!(sift_contrast_threshold > 0.0))
    throw std::invalid_argument("sift_contrast_threshold must be > 0, got " + std::to_string(sift_contrast_threshold));
  if (sift_contrast_reference_pixels < 0)
    throw std::invalid_argument("sift_contrast_reference_pixels must be >= 0, got " +
                                std::to_string(sift_contrast_reference_pixels));
  if (orb_fast_threshold < 1 || orb_fast_threshold > 255)
    throw std::invalid_argument("orb_fast_threshold must be in 1..255, got " + std::to_string(orb_fast_threshold));
  if (!(akaze_threshold > 0.0))
    throw std::invalid_argument("akaze_threshold must be > 0, got " + std::to_string(akaze_threshold));
  if (mask_border_px < 0)
    throw std::invalid_argument("mask_border_px must be >= 0, got " + std::to_string(mask_border_px));
}

FeatureExtractor::FeatureExtractor(const ExtractorParams& params) : params_(params)
{
  params_.validate();
  switch (params_.type)
  {
    case DetectorType::kSift:
      detector_ = cv::SIFT::create(params_.max_keypoints, 3, params_.sift_contrast_threshold);
      break;
    case DetectorType::kOrb:
      // Small edge threshold and patch: the AR.Drone 1.0 bottom camera is only 176 x 144.
      detector_ = cv::ORB::create(params_.max_keypoints, 1.2f, 4, 15, 0, 2, cv::ORB::HARRIS_SCORE, 15,
                                  params_.orb_fast_threshold);
      break;
    case DetectorType::kAkaze:
      detector_ = cv::AKAZE::create(cv::AKAZE::DESCRIPTOR_MLDB, 0, 3, static_cast<float>(params_.akaze_threshold));
      break;
  }
}

void FeatureExtractor::setMask(const cv::Mat& mask)
{
  if (!mask.empty() && mask.type() != CV_8UC1)
    throw std::invalid_argument("region-of-interest mask must be CV_8UC1");
  mask_ = mask.clone();
}

int FeatureExtractor::descriptorLength() const
{
  return detector_->descriptorSize();
}

double FeatureExtractor::siftContrastThreshold(const cv::Size& size) const
{
  const double pixels = static_cast<double>(size.width) * size.height;
  if (params_.sift_contrast_reference_pixels == 0 || !(pixels > 0.0))
    return params_.sift_contrast_threshold;
  // Never above the threshold as given: larger frames are already cut to the budget (raising it with sqrt(P)
  // left a 640x360 frame of the concrete floor with 7 keypoints).
  return params_.sift_contrast_threshold * std::min(1.0, std::sqrt(pixels / params_.sift_contrast_reference_pixels));
}

cv::Feature2D& FeatureExtractor::detectorFor(const cv::Size& size) const
{
  if (params_.type != DetectorType::kSift || siftContrastThreshold(size) == params_.sift_contrast_threshold)
    return *detector_;
  if (sized_detector_.empty() || size != sized_for_)
  {
    sized_detector_ = cv::SIFT::create(params_.max_keypoints, 3, siftContrastThreshold(size));
    sized_for_ = size;
  }
  return *sized_detector_;
}

cv::Mat FeatureExtractor::maskFor(const cv::Size& size) const
{
  if (mask_.empty() && params_.mask_border_px == 0)
    return cv::Mat();
  cv::Mat mask = mask_.empty() ? cv::Mat(size, CV_8UC1, cv::Scalar(255)) : mask_.clone();
  const int b = params_.mask_border_px;
  if (b > 0)
  {
    const cv::Rect inner(b, b, std::max(0, size.width - 2 * b), std::max(0, size.height - 2 * b));
    cv::Mat keep = cv::Mat::zeros(size, CV_8UC1);
    keep(inner).setTo(255);
    cv::bitwise_and(mask, keep, mask);
  }
  return mask;
}

bool FeatureExtractor::sameInOnePass(cv::Feature2D& detector, const cv::Mat& grey, const cv::Mat& mask,
                                     std::vector<cv::KeyPoint>* keypoints, cv::Mat* descriptors) const
{
  detector.detectAndCompute(grey, mask, *keypoints, *descriptors);
  if (keypoints->empty() || descriptors->empty() || descriptors->rows != static_cast<int>(keypoints->size()))
    return false;
  if (static_cast<int>(keypoints->size()) > params_.max_keypoints)
  {
    // Over the budget (ties at the budget's response): the cut detect() then compute() makes, retainBest
    // then the first max_keypoints, with each kept keypoint's descriptor row from this pass (the rows are
    // followed through the cut in class_id, which the comparison of responses does not look at).
    std::vector<cv::KeyPoint> kept = *keypoints;
    for (std::size_t i = 0; i < kept.size(); ++i)
      kept[i].class_id = static_cast<int>(i);
    cv::KeyPointsFilter::retainBest(kept, params_.max_keypoints);
    if (static_cast<int>(kept.size()) > params_.max_keypoints)
      kept.resize(params_.max_keypoints);
    cv::Mat rows(static_cast<int>(kept.size()), descriptors->cols, descriptors->type());
    for (std::size_t i = 0; i < kept.size(); ++i)
    {
      const int row = kept[i].class_id;
      descriptors->row(row).copyTo(rows.row(static_cast<int>(i)));
      kept[i].class_id = (*keypoints)[static_cast<std::size_t>(row)].class_id;
    }
    *keypoints = std::move(kept);
    *descriptors = rows;
  }
  // compute() on the kept keypoints builds the same scale space (and so the same descriptors) when one of
  // them is on octave -1; otherwise the caller describes *keypoints again.
  // Octave -1 (the upsampled image) is stored as 255 in the low byte of KeyPoint::octave.
  return std::any_of(keypoints->begin(), keypoints->end(),
                     [](const cv::KeyPoint& k) { return (k.octave & 255) == 255; });
}

ExtractStatus FeatureExtractor::extract(const cv::Mat& image, FrameFeatureSet* out, bool bgr) const
{
  out->type = params_.type;
  out->keypoints.clear();
  out->descriptors = cv::Mat(0, descriptorLength(), params_.type == DetectorType::kSift ? CV_32F : CV_8U);
  if (image.empty())
    return ExtractStatus::kEmptyImage;
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3 && image.channels() != 4))
    return ExtractStatus::kBadEncoding;
  if (!mask_.empty() && mask_.size() != image.size())
    return ExtractStatus::kMaskMismatch;

  cv::Mat grey;
  if (image.channels() == 1)
    grey = image;
  else if (image.channels() == 3)
    cv::cvtColor(image, grey, bgr ? cv::COLOR_BGR2GRAY : cv::COLOR_RGB2GRAY);
  else
    cv::cvtColor(image, grey, bgr ? cv::COLOR_BGRA2GRAY : cv::COLOR_RGBA2GRAY);

  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  const cv::Mat mask = maskFor(grey.size());
  cv::Feature2D& detector = detectorFor(grey.size());
  if (params_.type == DetectorType::kSift && sameInOnePass(detector, grey, mask, &keypoints, &descriptors))
  {
    out->keypoints = std::move(keypoints);
    out->descriptors = descriptors;
    return ExtractStatus::kOk;
  }
  descriptors.release();
  if (params_.type != DetectorType::kSift)  // SIFT's keypoints are already there
    detector.detect(grey, keypoints, mask);
  cv::KeyPointsFilter::retainBest(keypoints, params_.max_keypoints);
  if (static_cast<int>(keypoints.size()) > params_.max_keypoints)
    keypoints.resize(params_.max_keypoints);
  if (keypoints.empty())
    return ExtractStatus::kOk;
  detector.compute(grey, keypoints, descriptors);
  out->keypoints = std::move(keypoints);
  if (!descriptors.empty())
    out->descriptors = descriptors;
  else
    out->keypoints.clear();
  return ExtractStatus::kOk;
}

}  // namespace visual_map
