#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <opencv2/features2d.hpp>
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

// The SIFT threshold is for 320x240 frames; a smaller frame of the same field of view is searched with a
// threshold scaled by sqrt(pixels / reference), so it is not left with a third of the keypoints.
TEST(FeatureExtractor, SiftThresholdScalesWithFrameSize)
{
  ExtractorParams p;
  ASSERT_EQ(p.sift_contrast_reference_pixels, 320 * 240);
  p.max_keypoints = 5000;  // counts not cut by the budget
  const FeatureExtractor scaled(p);
  EXPECT_EQ(scaled.siftContrastThreshold(cv::Size(320, 240)), p.sift_contrast_threshold);
  EXPECT_NEAR(scaled.siftContrastThreshold(cv::Size(176, 144)), 0.04 * std::sqrt(176.0 * 144.0 / 76800.0), 1e-12);
  EXPECT_EQ(scaled.siftContrastThreshold(cv::Size(640, 360)), p.sift_contrast_threshold);  // never raised
  ExtractorParams off = p;
  off.sift_contrast_reference_pixels = 0;
  const FeatureExtractor unscaled(off);
  EXPECT_EQ(unscaled.siftContrastThreshold(cv::Size(176, 144)), p.sift_contrast_threshold);

  // 176x144: more keypoints than with the threshold as given.
  FrameFeatureSet a, b;
  const cv::Mat small = frame(176, 144);
  scaled.extract(small, &a);
  unscaled.extract(small, &b);
  EXPECT_GE(static_cast<double>(a.keypoints.size()), 1.3 * static_cast<double>(b.keypoints.size()))
      << a.keypoints.size() << " against " << b.keypoints.size();
  const std::size_t small_scaled = a.keypoints.size();
  // 320x240: the same features bit for bit, scaled or not.
  const cv::Mat reference = frame(320, 240);
  scaled.extract(reference, &a);
  unscaled.extract(reference, &b);
  ASSERT_EQ(a.keypoints.size(), b.keypoints.size());
  ASSERT_FALSE(a.keypoints.empty());
  EXPECT_EQ(cv::norm(a.descriptors, b.descriptors, cv::NORM_INF), 0.0);
  // Frames of alternating sizes through one extractor: each size its own threshold.
  scaled.extract(small, &a);
  EXPECT_EQ(a.keypoints.size(), small_scaled);

  off.sift_contrast_reference_pixels = -1;
  try
  {
    off.validate();
    FAIL();
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("sift_contrast_reference_pixels"), std::string::npos);
  }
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

// SIFT is extracted in one pass where that gives detect() then compute()'s features bit for bit (budgets cut
// among ties included), and in two otherwise: frames without a keypoint on the upsampled octave (a blurred floor).
TEST(FeatureExtractor, SiftFeaturesAreThoseOfDetectThenCompute)
{
  int without_octave_minus_1 = 0, with_octave_minus_1 = 0, cut_among_ties = 0;
  for (const int budget : {300, 37})
    for (const double blur : {0.0, 2.5, 6.0})
      for (const cv::Size size : {cv::Size(176, 144), cv::Size(320, 240)})
      {
        cv::Mat img = frame(size.width, size.height);
        if (blur > 0.0)
          cv::GaussianBlur(img, img, cv::Size(), blur);
        ExtractorParams p;
        p.max_keypoints = budget;
        FrameFeatureSet out;
        const FeatureExtractor extractor(p);
        ASSERT_EQ(extractor.extract(img, &out), ExtractStatus::kOk);
        cv::Mat grey;
        if (img.channels() == 3)
          cv::cvtColor(img, grey, cv::COLOR_RGB2GRAY);
        else
          grey = img;
        cv::Ptr<cv::SIFT> sift = cv::SIFT::create(budget, 3, extractor.siftContrastThreshold(img.size()));
        std::vector<cv::KeyPoint> kps;
        sift->detect(grey, kps);
        cv::KeyPointsFilter::retainBest(kps, budget);
        if (static_cast<int>(kps.size()) > budget)
        {
          ++cut_among_ties;
          kps.resize(budget);
        }
        cv::Mat desc;
        if (!kps.empty())
          sift->compute(grey, kps, desc);
        const bool minus1 =
            std::any_of(kps.begin(), kps.end(), [](const cv::KeyPoint& k) { return (k.octave & 255) == 255; });
        ++(minus1 ? with_octave_minus_1 : without_octave_minus_1);
        ASSERT_EQ(out.keypoints.size(), kps.size()) << size << " blur " << blur << " budget " << budget;
        for (std::size_t i = 0; i < kps.size(); ++i)
        {
          EXPECT_EQ(out.keypoints[i].pt, kps[i].pt);
          EXPECT_EQ(out.keypoints[i].size, kps[i].size);
          EXPECT_EQ(out.keypoints[i].angle, kps[i].angle);
          EXPECT_EQ(out.keypoints[i].response, kps[i].response);
          EXPECT_EQ(out.keypoints[i].octave, kps[i].octave);
        }
        if (kps.empty())
          continue;
        ASSERT_EQ(out.descriptors.size(), desc.size());
        ASSERT_EQ(out.descriptors.type(), desc.type());
        EXPECT_EQ(cv::norm(out.descriptors, desc, cv::NORM_INF), 0.0)
            << size << " blur " << blur << " budget " << budget;
      }
  EXPECT_GT(with_octave_minus_1, 0);
  EXPECT_GT(without_octave_minus_1, 0);  // the two-pass case is exercised
  EXPECT_GT(cut_among_ties, 0);          // and the budget cut among ties in one pass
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
