#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "sample_calibrations.h"
#include "synthetic_floor.h"
#include "visual_map/feature_extractor.h"

namespace visual_map
{
namespace
{
using test::deg;

cv::Mat frame(int w = 176, int h = 144)
{
  static const test::SyntheticFloor floor = test::makeFloor(3.0, 3.0, {{0.1, 0.1}});
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(w, h, deg(64.0));
  return test::renderFrame(floor, cam, test::bottomCameraAt(0.0, 0.0, 0.8, 0.3));
}

TEST(FeatureExtractor, ParamsValidateNamesTheKey)
{
  ExtractorParams p;
  EXPECT_NO_THROW(p.validate());
  p.max_keypoints = 0;
  try
  {
    p.validate();
    FAIL();
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("max_keypoints"), std::string::npos);
  }
  EXPECT_THROW(detectorTypeFromString("SURF"), std::invalid_argument);
  EXPECT_EQ(detectorTypeFromString("akaze"), DetectorType::kAkaze);
}

TEST(FeatureExtractor, EachDetectorGivesItsDescriptorLayout)
{
  const cv::Mat img = frame();
  struct Case
  {
    DetectorType type;
    int depth;
    int length;
  };
  for (const Case& c : {Case{DetectorType::kSift, CV_32F, 128}, Case{DetectorType::kOrb, CV_8U, 32},
                        Case{DetectorType::kAkaze, CV_8U, 61}})
  {
    ExtractorParams p;
    p.type = c.type;
    const FeatureExtractor ex(p);
    FrameFeatureSet out;
    ASSERT_EQ(ex.extract(img, &out), ExtractStatus::kOk);
    EXPECT_GT(out.keypoints.size(), 20u) << toString(c.type);
    EXPECT_LE(static_cast<int>(out.keypoints.size()), p.max_keypoints);
    EXPECT_EQ(out.descriptors.rows, static_cast<int>(out.keypoints.size()));
    EXPECT_EQ(out.descriptors.cols, c.length) << toString(c.type);
    EXPECT_EQ(out.descriptors.depth(), c.depth);
    EXPECT_EQ(out.binary(), c.type != DetectorType::kSift);
  }
}

TEST(FeatureExtractor, BudgetKeepsTheStrongest)
{
  const cv::Mat img = frame(320, 240);
  ExtractorParams p;
  p.max_keypoints = 1000;
  FrameFeatureSet all, few;
  FeatureExtractor(p).extract(img, &all);
  p.max_keypoints = 20;
  FeatureExtractor(p).extract(img, &few);
  ASSERT_GT(all.keypoints.size(), 40u);
  ASSERT_LE(few.keypoints.size(), 20u);
  ASSERT_GE(few.keypoints.size(), 15u);
  std::vector<float> r;
  for (const auto& k : all.keypoints)
    r.push_back(k.response);
  std::sort(r.rbegin(), r.rend());
  for (const auto& k : few.keypoints)
    EXPECT_GE(k.response, r[30]);
}

TEST(FeatureExtractor, ContrastThresholdReducesKeypoints)
{
  const cv::Mat img = frame(320, 240);
  ExtractorParams p;
  p.max_keypoints = 5000;
  FrameFeatureSet low, high;
  FeatureExtractor(p).extract(img, &low);
  p.sift_contrast_threshold = 0.12;
  FeatureExtractor(p).extract(img, &high);
  EXPECT_LT(high.keypoints.size(), low.keypoints.size());
}

TEST(FeatureExtractor, MaskAndBorderRestrictKeypoints)
{
  const cv::Mat img = frame(320, 240);
  ExtractorParams p;
  p.mask_border_px = 40;
  FeatureExtractor ex(p);
  FrameFeatureSet out;
  ex.extract(img, &out);
  ASSERT_FALSE(out.keypoints.empty());
  for (const auto& k : out.keypoints)
  {
    EXPECT_GE(k.pt.x, 39.0f);
    EXPECT_LE(k.pt.x, 320 - 39.0f);
    EXPECT_GE(k.pt.y, 39.0f);
    EXPECT_LE(k.pt.y, 240 - 39.0f);
  }
  cv::Mat left = cv::Mat::zeros(240, 320, CV_8UC1);
  left(cv::Rect(0, 0, 160, 240)).setTo(255);
  ex.setMask(left);
  ex.extract(img, &out);
  ASSERT_FALSE(out.keypoints.empty());
  for (const auto& k : out.keypoints)
    EXPECT_LT(k.pt.x, 161.0f);
}

TEST(FeatureExtractor, BadImagesAreRefusedOrEmpty)
{
  const FeatureExtractor ex{ExtractorParams()};
  FrameFeatureSet out;
  EXPECT_EQ(ex.extract(cv::Mat(), &out), ExtractStatus::kEmptyImage);
  EXPECT_EQ(ex.extract(cv::Mat(144, 176, CV_16UC1, cv::Scalar(0)), &out), ExtractStatus::kBadEncoding);
  EXPECT_EQ(ex.extract(cv::Mat(144, 176, CV_8UC3, cv::Scalar(0, 0, 0)), &out), ExtractStatus::kOk);
  EXPECT_TRUE(out.keypoints.empty());
  EXPECT_EQ(out.descriptors.rows, 0);
  EXPECT_EQ(out.descriptors.cols, 128);
  FeatureExtractor masked{ExtractorParams()};
  masked.setMask(cv::Mat(10, 10, CV_8UC1, cv::Scalar(255)));
  EXPECT_EQ(masked.extract(frame(), &out), ExtractStatus::kMaskMismatch);
}

}  // namespace
}  // namespace visual_map
