// The localizer core on frames rendered from a drawn floor with real SIFT/ORB features, against a
// feature map built from frames at known poses. Ground truth is the pose each frame was rendered at.
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "localizer/localizer.h"
#include "synthetic_floor.h"

namespace localizer
{
namespace
{
using synthetic::Detector;
using synthetic::DronePose;

double deg(double d)
{
  return d * EIGEN_PI / 180.0;
}

double angleDiff(double a, double b)
{
  return std::atan2(std::sin(a - b), std::cos(a - b));
}

LocalizerParams paramsFor(Mode mode)
{
  LocalizerParams p;
  p.mode = mode;
  return p;
}

// A 5 m x 5 m floor mapped over [-1.6, 1.6]^2 from 0.8 m with a 176x144 camera (the AR.Drone 1.0
// bottom camera), for each descriptor kind.
class SmallMap : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    cv::setNumThreads(1);  // the suite shares two cores
    floor_ = std::make_unique<synthetic::Floor>(
        synthetic::Floor::generate(Eigen::Vector2d(-2.5, -2.5), Eigen::Vector2d(2.5, 2.5), 0.004, 7));
    renderer_ = std::make_unique<synthetic::Renderer>(*floor_, synthetic::intrinsics(176, 144));
    caster_ = std::make_unique<Localizer>(LocalizerParams());
    std::string why;
    ASSERT_TRUE(caster_->setCamera(synthetic::intrinsics(176, 144), visual_map::defaultBottomCameraMount(), &why));
    sift_map_ = std::make_unique<FeatureMap>();
    orb_map_ = std::make_unique<FeatureMap>();
    synthetic::buildMap(sift_map_.get(), *renderer_, *caster_, Eigen::Vector2d(-1.6, -1.6), Eigen::Vector2d(1.6, 1.6),
                        0.4, 0.8, Detector::kSift);
    synthetic::buildMap(orb_map_.get(), *renderer_, *caster_, Eigen::Vector2d(-1.6, -1.6), Eigen::Vector2d(1.6, 1.6),
                        0.4, 0.8, Detector::kOrb);
  }
  static void TearDownTestSuite()
  {
    sift_map_.reset();
    orb_map_.reset();
    caster_.reset();
    renderer_.reset();
    floor_.reset();
  }

  static std::unique_ptr<Localizer> make(Mode mode)
  {
    auto l = std::make_unique<Localizer>(paramsFor(mode));
    std::string why;
    EXPECT_TRUE(l->setCamera(synthetic::intrinsics(176, 144), visual_map::defaultBottomCameraMount(), &why)) << why;
    return l;
  }

  static DronePose truth()
  {
    DronePose p;
    p.p_m = Eigen::Vector3d(0.23, -0.17, 0.8);
    p.roll_rad = 0.03;
    p.pitch_rad = -0.02;
    p.yaw_rad = 0.4;
    return p;
  }

  // The estimate is the truth offset by (0.30 m, -0.20 m, 5 deg).
  static PoseEstimate offsetEstimate(const DronePose& t)
  {
    DronePose e = t;
    e.p_m.x() += 0.30;
    e.p_m.y() -= 0.20;
    e.yaw_rad += deg(5.0);
    return synthetic::estimateFrom(e, 0.2, 0.1);
  }

  static void expectRecovered(const LocalizationOutcome& r, const DronePose& t)
  {
    ASSERT_TRUE(r.fix()) << toString(r.status) << ": " << r.message;
    EXPECT_NEAR(r.corrected.x_m, t.p_m.x(), 0.005);
    EXPECT_NEAR(r.corrected.y_m, t.p_m.y(), 0.005);
    EXPECT_TRUE(r.yaw_corrected);
    EXPECT_NEAR(angleDiff(r.corrected.yaw_rad, t.yaw_rad), 0.0, deg(0.2));
  }

  static std::unique_ptr<synthetic::Floor> floor_;
  static std::unique_ptr<synthetic::Renderer> renderer_;
  static std::unique_ptr<Localizer> caster_;
  static std::unique_ptr<FeatureMap> sift_map_;
  static std::unique_ptr<FeatureMap> orb_map_;
};

std::unique_ptr<synthetic::Floor> SmallMap::floor_;
std::unique_ptr<synthetic::Renderer> SmallMap::renderer_;
std::unique_ptr<Localizer> SmallMap::caster_;
std::unique_ptr<FeatureMap> SmallMap::sift_map_;
std::unique_ptr<FeatureMap> SmallMap::orb_map_;

TEST_F(SmallMap, MapIsBuiltFromRealFeatures)
{
  EXPECT_GT(sift_map_->size(), 300u);
  EXPECT_GT(orb_map_->size(), 300u);
  EXPECT_EQ(sift_map_->format(), DescriptorFormat::kFloat32);
  EXPECT_EQ(sift_map_->descriptorLength(), 128);
  EXPECT_EQ(orb_map_->format(), DescriptorFormat::kBinary);
  EXPECT_EQ(orb_map_->descriptorLength(), 32);
}

TEST_F(SmallMap, RefinedRecoversTheOffsetWithBothDescriptorKinds)
{
  const DronePose t = truth();
  const cv::Mat image = renderer_->render(t);
  for (Detector det : {Detector::kSift, Detector::kOrb})
  {
    SCOPED_TRACE(det == Detector::kSift ? "SIFT" : "ORB");
    const Frame frame = synthetic::toFrame(synthetic::extract(image, det), 1.0);
    const FeatureMap& map = det == Detector::kSift ? *sift_map_ : *orb_map_;
    auto loc = make(Mode::kRefined);
    const LocalizationOutcome r = loc->process(frame, offsetEstimate(t), map);
    expectRecovered(r, t);
    EXPECT_GE(r.inliers, 10u);
    // The fix is about the offset that was put in.
    EXPECT_NEAR(r.translation_m.x(), -0.30, 0.03);
    EXPECT_NEAR(r.translation_m.y(), 0.20, 0.03);
    EXPECT_NEAR(r.yaw_correction_rad, -deg(5.0), deg(0.2));
    // Covariance from the inlier spread: a few mm, yaw measured.
    EXPECT_GE(r.covariance(0, 0), 0.01 * 0.01 - 1e-12);  // the floor
    EXPECT_LT(r.covariance(0, 0), 0.02 * 0.02);
    EXPECT_LT(r.covariance(2, 2), deg(1.0) * deg(1.0));
  }
}

// The paper's method needs the estimated yaw close to the true one (section 3.4: a large yaw
// error lowers c_T). At the 5 deg offset it still fixes the translation but c_T stays below the
// yaw threshold, so the position keeps the rotation's lever-arm error; at 1 deg it corrects yaw
// with Kabsch.
TEST_F(SmallMap, PaperFixesTheOffsetAndCorrectsYawWhenCloseEnough)
{
  const DronePose t = truth();
  const cv::Mat image = renderer_->render(t);
  for (Detector det : {Detector::kSift, Detector::kOrb})
  {
    SCOPED_TRACE(det == Detector::kSift ? "SIFT" : "ORB");
    const Frame frame = synthetic::toFrame(synthetic::extract(image, det), 1.0);
    const FeatureMap& map = det == Detector::kSift ? *sift_map_ : *orb_map_;
    {
      auto loc = make(Mode::kPaper);
      const LocalizationOutcome r = loc->process(frame, offsetEstimate(t), map);
      ASSERT_TRUE(r.fix()) << r.message;
      EXPECT_GT(r.confidence, loc->params().fix_confidence);
      EXPECT_NEAR(r.corrected.x_m, t.p_m.x(), 0.03);
      EXPECT_NEAR(r.corrected.y_m, t.p_m.y(), 0.03);
      // Covariance of eq. 15-16.
      EXPECT_NEAR(r.covariance(0, 0), std::pow(std::max(r.sigma_x_m, 0.01), 2), 1e-12);
      EXPECT_NEAR(r.covariance(1, 1), std::pow(std::max(r.sigma_y_m, 0.01), 2), 1e-12);
      if (!r.yaw_corrected)
      {
        EXPECT_EQ(r.covariance(2, 2), kUnmeasuredVariance);
        EXPECT_LT(r.confidence, loc->params().yaw_confidence);
      }
    }
    {
      auto loc = make(Mode::kPaper);
      DronePose e = t;
      e.p_m.x() += 0.30;
      e.p_m.y() -= 0.20;
      e.yaw_rad += deg(1.0);
      const LocalizationOutcome r = loc->process(frame, synthetic::estimateFrom(e, 0.2, 0.1), map);
      ASSERT_TRUE(r.fix()) << r.message;
      EXPECT_TRUE(r.yaw_corrected);
      EXPECT_GT(r.confidence, loc->params().yaw_confidence);
      EXPECT_NEAR(r.corrected.x_m, t.p_m.x(), 0.005);
      EXPECT_NEAR(r.corrected.y_m, t.p_m.y(), 0.005);
      EXPECT_NEAR(angleDiff(r.corrected.yaw_rad, t.yaw_rad), 0.0, deg(0.3));
      EXPECT_EQ(r.covariance(2, 2), std::pow(loc->params().paper_sigma_yaw_rad, 2));
    }
  }
}

TEST_F(SmallMap, HalfTheMatchesOutliersStillRecovered)
{
  const DronePose t = truth();
  Frame frame = synthetic::toFrame(synthetic::extract(renderer_->render(t), Detector::kSift), 1.0);
  // Every other keypoint moves to a random pixel: its descriptor still finds its map feature,
  // but the pair now votes for a wrong translation.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 175.0);
  std::uniform_real_distribution<double> v(0.0, 143.0);
  for (std::size_t i = 0; i < frame.keypoints_px.size(); i += 2)
  {
    frame.keypoints_px[i] = Eigen::Vector2d(u(rng), v(rng));
  }
  for (Mode mode : {Mode::kPaper, Mode::kRefined})
  {
    SCOPED_TRACE(toString(mode));
    auto loc = make(mode);
    const LocalizationOutcome r = loc->process(frame, offsetEstimate(t), *sift_map_);
    if (mode == Mode::kRefined)
    {
      expectRecovered(r, t);
    }
    else
    {
      ASSERT_TRUE(r.fix()) << r.message;
      EXPECT_NEAR(r.corrected.x_m, t.p_m.x(), 0.03);
      EXPECT_NEAR(r.corrected.y_m, t.p_m.y(), 0.03);
    }
    // No moved keypoint is among the inliers (a random pixel lands within 5 cm of its true spot rarely).
    std::size_t moved_inliers = 0;
    for (std::size_t i = 0; i < r.pairs.size(); ++i)
    {
      if (r.inlier[i] && r.pair_keypoint[i] % 2 == 0)
      {
        ++moved_inliers;
      }
    }
    EXPECT_LE(moved_inliers, 2u);
  }
}

TEST_F(SmallMap, FeaturelessFrameGivesNoFix)
{
  const cv::Mat blank(144, 176, CV_8U, cv::Scalar(128));
  const Frame frame = synthetic::toFrame(synthetic::extract(blank, Detector::kSift), 1.0);
  EXPECT_EQ(frame.keypoints_px.size(), 0u);
  for (Mode mode : {Mode::kPaper, Mode::kRefined})
  {
    auto loc = make(mode);
    const LocalizationOutcome r = loc->process(frame, offsetEstimate(truth()), *sift_map_);
    EXPECT_FALSE(r.fix());
    EXPECT_EQ(r.status, Status::kFewFeatures) << r.message;
  }
}

TEST_F(SmallMap, AllToOneGivesNoFix)
{
  const DronePose t = truth();
  const PoseEstimate e = offsetEstimate(t);
  const FloorFeatures window = sift_map_->window(Eigen::Vector2d(t.p_m.x(), t.p_m.y()), 0.5);
  ASSERT_GT(window.size(), 0u);
  const cv::Mat one = window.descriptors.row(0);
  std::mt19937 rng(5);
  for (double spread_px : {80.0, 0.5})
  {
    // 60 frame features, every one with the same descriptor (that of one map feature), spread
    // over the frame or bunched in half a pixel (where their offsets agree and c_T is high).
    Frame frame;
    frame.stamp_s = 1.0;
    std::uniform_real_distribution<double> d(-spread_px, spread_px);
    for (int i = 0; i < 60; ++i)
    {
      frame.keypoints_px.emplace_back(88.0 + d(rng), 72.0 + std::min(60.0, std::abs(d(rng))) * (i % 2 ? 1 : -1));
      frame.descriptors.push_back(one);
    }
    for (Mode mode : {Mode::kPaper, Mode::kRefined})
    {
      SCOPED_TRACE(std::string(toString(mode)) + " spread " + std::to_string(spread_px));
      auto loc = make(mode);
      const LocalizationOutcome r = loc->process(frame, e, *sift_map_);
      EXPECT_FALSE(r.fix()) << r.message;
      if (spread_px < 1.0 && mode == Mode::kPaper)
      {
        EXPECT_EQ(r.status, Status::kDegenerate) << r.message;
      }
    }
  }
}

TEST_F(SmallMap, WindowFollowsTheCovariance)
{
  const DronePose t = truth();
  const Frame frame = synthetic::toFrame(synthetic::extract(renderer_->render(t), Detector::kSift), 1.0);
  LocalizerParams p;
  p.window_min_margin_m = 0.25;
  p.window_max_margin_m = 1.0;
  p.relocalization = false;
  double last_half = 0.0;
  std::size_t last_cells = 0;
  double radius = 0.0;
  for (double sigma : {0.01, 0.1, 0.2, 0.3, 1.0})
  {
    SCOPED_TRACE("sigma " + std::to_string(sigma));
    Localizer loc(p);
    std::string why;
    ASSERT_TRUE(loc.setCamera(synthetic::intrinsics(176, 144), visual_map::defaultBottomCameraMount(), &why));
    const PoseEstimate e = synthetic::estimateFrom(t, sigma, 0.01);
    const LocalizationOutcome r = loc.process(frame, e, *sift_map_);
    // Centred on the cast features: straight below the drone up to the small tilt.
    EXPECT_NEAR(r.window_centre_m.x(), t.p_m.x(), 0.1);
    EXPECT_NEAR(r.window_centre_m.y(), t.p_m.y(), 0.1);
    if (sigma == 0.01)
    {
      radius = r.window_half_extent_m - 0.25;  // the minimum margin applies
      EXPECT_GT(radius, 0.2);
      EXPECT_LT(radius, 0.8);
    }
    const double margin = std::clamp(3.0 * (sigma + radius * 0.01), 0.25, 1.0);  // sigma_yaw 0.01 rad
    EXPECT_NEAR(r.window_half_extent_m, radius + margin, 1e-6);
    EXPECT_GE(r.window_half_extent_m, last_half);
    EXPECT_GE(r.map_features, last_cells);
    // Every cell returned lies in the window.
    for (std::size_t i = 0; i < r.pairs.size(); ++i)
    {
      EXPECT_LE((r.pairs[i].map_m - r.window_centre_m).cwiseAbs().maxCoeff(), r.window_half_extent_m + 1e-9);
    }
    // Beyond the maximum margin the localizer declares itself lost.
    EXPECT_EQ(r.lost, 3.0 * sigma > 1.0);
    last_half = r.window_half_extent_m;
    last_cells = r.map_features;
  }
  EXPECT_GT(last_cells, 0u);
}

TEST_F(SmallMap, LostAfterNFailedFramesThenFoundAgain)
{
  LocalizerParams p;
  p.lost_after_failures = 3;
  Localizer loc(p);
  std::string why;
  ASSERT_TRUE(loc.setCamera(synthetic::intrinsics(176, 144), visual_map::defaultBottomCameraMount(), &why));
  const cv::Mat blank(144, 176, CV_8U, cv::Scalar(128));
  const Frame featureless = synthetic::toFrame(synthetic::extract(blank, Detector::kSift), 0.0);
  const DronePose t = truth();
  for (int i = 0; i < 3; ++i)
  {
    Frame f = featureless;
    f.stamp_s = 1.0 + i;
    const LocalizationOutcome r = loc.process(f, synthetic::estimateFrom(t, 0.05, 0.01), *sift_map_);
    EXPECT_FALSE(r.fix());
    EXPECT_EQ(r.lost, i == 2);
  }
  EXPECT_TRUE(loc.lost());
  // Lost: a good frame goes through the whole-map search; the estimate already agrees, so found.
  Frame good = synthetic::toFrame(synthetic::extract(renderer_->render(t), Detector::kSift), 10.0);
  const LocalizationOutcome r = loc.process(good, synthetic::estimateFrom(t, 0.05, 0.01), *sift_map_);
  ASSERT_TRUE(r.fix()) << r.message;
  EXPECT_TRUE(r.found);
  EXPECT_FALSE(loc.lost());
  EXPECT_NEAR(r.corrected.x_m, t.p_m.x(), 0.01);
  EXPECT_NEAR(r.corrected.y_m, t.p_m.y(), 0.01);
}

TEST_F(SmallMap, BinaryDescriptorsRelocalizeThroughLsh)
{
  const DronePose t = truth();
  const Frame frame = synthetic::toFrame(synthetic::extract(renderer_->render(t), Detector::kOrb), 1.0);
  DronePose e = t;
  e.p_m.x() -= 1.2;
  e.p_m.y() += 0.5;
  e.yaw_rad -= 0.6;
  for (Mode mode : {Mode::kPaper, Mode::kRefined})
  {
    SCOPED_TRACE(toString(mode));
    auto loc = make(mode);
    // 3 sigma = 3 m is beyond the window's 2 m maximum: lost at once, whole-map search.
    const LocalizationOutcome r = loc->process(frame, synthetic::estimateFrom(e, 1.0, 0.5), *orb_map_);
    ASSERT_EQ(r.status, Status::kRelocalized) << r.message;
    EXPECT_TRUE(r.lost);
    EXPECT_EQ(r.map_features, orb_map_->size());
    EXPECT_NEAR(r.corrected.x_m, t.p_m.x(), 0.02);
    EXPECT_NEAR(r.corrected.y_m, t.p_m.y(), 0.02);
    EXPECT_NEAR(angleDiff(r.corrected.yaw_rad, t.yaw_rad), 0.0, deg(1.0));
  }
}

TEST_F(SmallMap, BelowMinAltitudeNoAttemptAndNoFailure)
{
  const DronePose t = truth();
  const Frame frame = synthetic::toFrame(synthetic::extract(renderer_->render(t), Detector::kSift), 1.0);
  LocalizerParams p = paramsFor(Mode::kRefined);
  p.min_altitude_m = 0.9;  // the frame is taken at 0.8 m
  Localizer loc(p);
  std::string why;
  ASSERT_TRUE(loc.setCamera(synthetic::intrinsics(176, 144), visual_map::defaultBottomCameraMount(), &why)) << why;
  const LocalizationOutcome low = loc.process(frame, synthetic::estimateFrom(t, 0.02, 0.01), *sift_map_);
  EXPECT_EQ(low.status, Status::kLowAltitude) << low.message;
  EXPECT_FALSE(low.fix());
  EXPECT_EQ(loc.consecutiveFailures(), 0);
  // The same frame from a localizer without the gate fixes.
  auto plain = make(Mode::kRefined);
  EXPECT_TRUE(plain->process(frame, synthetic::estimateFrom(t, 0.02, 0.01), *sift_map_).fix());
}

// Loop closure while mapping: with refined_min_cell_age_s, the cells mapped long enough ago win
// over recent ones that carry the estimate's own drift.
TEST_F(SmallMap, OldCellsWinOverRecentOnesWhenAsked)
{
  const DronePose t = truth();
  const Frame frame = synthetic::toFrame(synthetic::extract(renderer_->render(t), Detector::kSift), 100.0);
  // The map twice: the true cells mapped at 0 s, and the same cells shifted by 8 cm mapped at 99 s
  // (the drifted re-mapping of the last second), under other cell keys.
  FeatureMap map;
  std::string why;
  for (int copy = 0; copy < 2; ++copy)
  {
    const Eigen::Vector2d shift = copy == 0 ? Eigen::Vector2d::Zero() : Eigen::Vector2d(0.08, 0.0);
    std::vector<Eigen::Vector2i> cells;
    std::vector<Eigen::Vector2d> positions;
    std::vector<float> responses;
    for (std::size_t i = 0; i < sift_map_->size(); ++i)
    {
      cells.emplace_back(static_cast<int>(i), copy);
      positions.push_back(sift_map_->positions()[i] + shift);
      responses.push_back(1.0F);
    }
    ASSERT_TRUE(map.upsert(DescriptorFormat::kFloat32, sift_map_->cellSize(), cells, positions, responses,
                           sift_map_->descriptors(), &why, copy == 0 ? 0.0 : 99.0))
        << why;
  }
  LocalizerParams p = paramsFor(Mode::kRefined);
  p.refined_ratio = 0.0;  // every descriptor is there twice
  p.refined_min_cell_age_s = 10.0;
  Localizer loc(p);
  ASSERT_TRUE(loc.setCamera(synthetic::intrinsics(176, 144), visual_map::defaultBottomCameraMount(), &why)) << why;
  DronePose e = t;
  e.p_m.x() += 0.08;  // the drifted estimate agrees with the recent cells
  const LocalizationOutcome r = loc.process(frame, synthetic::estimateFrom(e, 0.05, 0.01), map);
  ASSERT_TRUE(r.fix()) << r.message;
  EXPECT_NEAR(r.corrected.x_m, t.p_m.x(), 0.01);
  EXPECT_NEAR(r.corrected.y_m, t.p_m.y(), 0.01);
}

// refined_fresh_sigma_yaw_rad: a fix on cells mapped less than refined_min_cell_age_s before the frame
// (tracking against the map being built) gets that yaw sigma floor, or no yaw at all with 0; the same
// frame on old cells keeps min_sigma_yaw_rad.
TEST_F(SmallMap, FixesOnFreshCellsGetTheirOwnYawSigma)
{
  const DronePose t = truth();
  const Frame frame = synthetic::toFrame(synthetic::extract(renderer_->render(t), Detector::kSift), 100.0);
  DronePose e = t;
  e.p_m.x() += 0.04;
  e.yaw_rad += deg(1.0);
  const PoseEstimate estimate = synthetic::estimateFrom(e, 0.05, 0.02);
  std::string why;
  auto mapStamped = [&](double stamp_s)
  {
    FeatureMap map;
    std::vector<Eigen::Vector2i> cells;
    std::vector<Eigen::Vector2d> positions;
    std::vector<float> responses;
    for (std::size_t i = 0; i < sift_map_->size(); ++i)
    {
      cells.emplace_back(static_cast<int>(i), 0);
      positions.push_back(sift_map_->positions()[i]);
      responses.push_back(1.0F);
    }
    EXPECT_TRUE(map.upsert(DescriptorFormat::kFloat32, sift_map_->cellSize(), cells, positions, responses,
                           sift_map_->descriptors(), &why, stamp_s))
        << why;
    return map;
  };
  const FeatureMap fresh = mapStamped(99.5);
  const FeatureMap old = mapStamped(50.0);
  auto run = [&](double fresh_sigma, const FeatureMap& map)
  {
    LocalizerParams p = paramsFor(Mode::kRefined);
    p.refined_min_cell_age_s = 10.0;
    p.refined_fresh_sigma_yaw_rad = fresh_sigma;
    Localizer loc(p);
    EXPECT_TRUE(loc.setCamera(synthetic::intrinsics(176, 144), visual_map::defaultBottomCameraMount(), &why));
    return loc.process(frame, estimate, map);
  };
  // Fresh cells, sigma floor 0.02 rad: the yaw corrected, with at least that sigma.
  const LocalizationOutcome wide = run(0.02, fresh);
  ASSERT_TRUE(wide.fix()) << wide.message;
  EXPECT_TRUE(wide.yaw_corrected);
  EXPECT_NEAR(angleDiff(wide.corrected.yaw_rad, t.yaw_rad), 0.0, deg(0.3));
  EXPECT_GE(wide.covariance(2, 2), 0.02 * 0.02 - 1e-12);
  // Fresh cells, 0: x, y only, the yaw unmeasured; the position still near the truth (the 1 deg yaw
  // error turns the footprint about its centre, not the drone away from it).
  const LocalizationOutcome none = run(0.0, fresh);
  ASSERT_TRUE(none.fix()) << none.message;
  EXPECT_FALSE(none.yaw_corrected);
  EXPECT_EQ(none.corrected.yaw_rad, estimate.yaw_rad);
  EXPECT_EQ(none.covariance(2, 2), kUnmeasuredVariance);
  EXPECT_NEAR(none.corrected.x_m, t.p_m.x(), 0.02);
  EXPECT_NEAR(none.corrected.y_m, t.p_m.y(), 0.02);
  // Old cells: the fresh floor does not apply; the yaw sigma is the fit's, floored at min_sigma_yaw_rad.
  const LocalizationOutcome on_old = run(0.0, old);
  ASSERT_TRUE(on_old.fix()) << on_old.message;
  EXPECT_TRUE(on_old.yaw_corrected);
  EXPECT_NEAR(angleDiff(on_old.corrected.yaw_rad, t.yaw_rad), 0.0, deg(0.3));
  EXPECT_LT(on_old.covariance(2, 2), 0.02 * 0.02);
  EXPECT_GE(on_old.covariance(2, 2), std::pow(paramsFor(Mode::kRefined).min_sigma_yaw_rad, 2) - 1e-12);
}

TEST_F(SmallMap, BadInputGivesAClearStatusAndNoFix)
{
  const DronePose t = truth();
  const Frame frame = synthetic::toFrame(synthetic::extract(renderer_->render(t), Detector::kSift), 5.0);
  const PoseEstimate good = synthetic::estimateFrom(t, 0.05, 0.01);

  Localizer no_camera{LocalizerParams()};
  EXPECT_EQ(no_camera.process(frame, good, *sift_map_).status, Status::kNoCamera);
  std::string why;
  visual_map::CameraIntrinsics bad = synthetic::intrinsics(176, 144);
  bad.fx = -1.0;
  EXPECT_FALSE(no_camera.setCamera(bad, visual_map::defaultBottomCameraMount(), &why));
  EXPECT_FALSE(why.empty());

  auto loc = make(Mode::kRefined);
  PoseEstimate nan_cov = good;
  nan_cov.covariance(0, 0) = std::nan("");
  EXPECT_EQ(loc->process(frame, nan_cov, *sift_map_).status, Status::kBadCovariance);
  PoseEstimate not_pd = good;
  not_pd.covariance(0, 1) = not_pd.covariance(1, 0) = 1.0;  // |rho| > 1
  EXPECT_EQ(loc->process(frame, not_pd, *sift_map_).status, Status::kBadCovariance);
  PoseEstimate asym = good;
  asym.covariance(0, 1) = 1e-3;
  EXPECT_EQ(loc->process(frame, asym, *sift_map_).status, Status::kBadCovariance);
  PoseEstimate zero = good;
  zero.covariance.setZero();
  EXPECT_EQ(loc->process(frame, zero, *sift_map_).status, Status::kBadCovariance);
  PoseEstimate nan_pose = good;
  nan_pose.yaw_rad = std::nan("");
  EXPECT_EQ(loc->process(frame, nan_pose, *sift_map_).status, Status::kBadPose);
  PoseEstimate upside_down = good;
  upside_down.roll_rad = EIGEN_PI;
  EXPECT_EQ(loc->process(frame, upside_down, *sift_map_).status, Status::kBadPose);

  Frame mismatched = frame;
  mismatched.keypoints_px.pop_back();
  EXPECT_EQ(loc->process(mismatched, good, *sift_map_).status, Status::kBadFrame);
  Frame nan_desc = frame;
  nan_desc.descriptors = frame.descriptors.clone();
  nan_desc.descriptors.at<float>(0, 0) = std::nanf("");
  EXPECT_EQ(loc->process(nan_desc, good, *sift_map_).status, Status::kBadFrame);
  // SIFT frame against the ORB map.
  EXPECT_EQ(loc->process(frame, good, *orb_map_).status, Status::kBadFrame);

  // Nothing so far counted: the good frame fixes.
  const LocalizationOutcome ok = loc->process(frame, good, *sift_map_);
  EXPECT_TRUE(ok.fix()) << ok.message;
  // Same stamp again, then an older one: out of order.
  EXPECT_EQ(loc->process(frame, good, *sift_map_).status, Status::kOutOfOrder);
  Frame older = frame;
  older.stamp_s = 4.0;
  const LocalizationOutcome r_old = loc->process(older, good, *sift_map_);
  EXPECT_EQ(r_old.status, Status::kOutOfOrder);
  EXPECT_FALSE(r_old.fix());
  EXPECT_NE(r_old.message.find("not after"), std::string::npos);

  // A window with no map cells (the estimate far from the map, small covariance).
  PoseEstimate far = good;
  far.p_map_base_m.x() += 40.0;
  Frame later = frame;
  later.stamp_s = 6.0;
  const LocalizationOutcome r_far = loc->process(later, far, *sift_map_);
  EXPECT_EQ(r_far.status, Status::kEmptyWindow) << r_far.message;
  EXPECT_FALSE(r_far.fix());
  // An empty map.
  later.stamp_s = 7.0;
  EXPECT_EQ(loc->process(later, good, FeatureMap()).status, Status::kMapEmpty);
  EXPECT_EQ(loc->consecutiveFailures(), 1);
}

TEST(LocalizerParams, ValidateNamesTheBadKey)
{
  LocalizerParams p;
  EXPECT_NO_THROW(p.validate());
  p.window_max_margin_m = 0.1;
  try
  {
    p.validate();
    FAIL() << "accepted max margin below min";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("window_max_margin_m"), std::string::npos);
  }
  LocalizerParams q;
  q.theta_d_m = 0.0;
  EXPECT_THROW(Localizer{q}, std::invalid_argument);
  Mode m;
  EXPECT_TRUE(parseMode("refined", &m));
  EXPECT_EQ(m, Mode::kRefined);
  EXPECT_FALSE(parseMode("Paper", &m));
}

// A 20 m x 20 m floor mapped from 2 m with a 320x240 camera; frames taken anywhere on it at
// 1 m with the 176x144 camera, with the estimate 3 m and 0.5 rad off.
class LargeMap : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    cv::setNumThreads(1);  // the suite shares two cores
    floor_ = std::make_unique<synthetic::Floor>(
        synthetic::Floor::generate(Eigen::Vector2d(-10.5, -10.5), Eigen::Vector2d(10.5, 10.5), 0.006, 11));
    synthetic::Renderer mapper(*floor_, synthetic::intrinsics(320, 240));
    Localizer caster{LocalizerParams()};
    std::string why;
    ASSERT_TRUE(caster.setCamera(synthetic::intrinsics(320, 240), visual_map::defaultBottomCameraMount(), &why));
    map_ = std::make_unique<FeatureMap>();
    synthetic::buildMap(map_.get(), mapper, caster, Eigen::Vector2d(-10.0, -10.0), Eigen::Vector2d(10.0, 10.0), 1.7,
                        2.0, Detector::kSift);
    renderer_ = std::make_unique<synthetic::Renderer>(*floor_, synthetic::intrinsics(176, 144));
  }
  static void TearDownTestSuite()
  {
    map_.reset();
    renderer_.reset();
    floor_.reset();
  }
  static std::unique_ptr<synthetic::Floor> floor_;
  static std::unique_ptr<synthetic::Renderer> renderer_;
  static std::unique_ptr<FeatureMap> map_;
};

std::unique_ptr<synthetic::Floor> LargeMap::floor_;
std::unique_ptr<synthetic::Renderer> LargeMap::renderer_;
std::unique_ptr<FeatureMap> LargeMap::map_;

TEST_F(LargeMap, RelocalizesAFrameTakenAnywhere)
{
  EXPECT_GT(map_->size(), 10000u);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> where(-9.0, 9.0);
  std::uniform_real_distribution<double> heading(-EIGEN_PI, EIGEN_PI);
  for (Mode mode : {Mode::kPaper, Mode::kRefined})
  {
    auto loc = std::make_unique<Localizer>(paramsFor(mode));
    std::string why;
    ASSERT_TRUE(loc->setCamera(synthetic::intrinsics(176, 144), visual_map::defaultBottomCameraMount(), &why));
    int found = 0;
    const int trials = 6;
    for (int k = 0; k < trials; ++k)
    {
      DronePose t;
      t.p_m = Eigen::Vector3d(where(rng), where(rng), 1.0);
      t.yaw_rad = heading(rng);
      t.roll_rad = 0.02;
      DronePose e = t;
      const double dir = heading(rng);
      e.p_m.x() += 3.0 * std::cos(dir);
      e.p_m.y() += 3.0 * std::sin(dir);
      e.yaw_rad += (k % 2 ? 0.5 : -0.5);
      // Kidnapped: the EKF's covariance outgrew the window, so the localizer searches the whole map.
      const Frame frame = synthetic::toFrame(synthetic::extract(renderer_->render(t), Detector::kSift),
                                             1.0 + k + 100.0 * (mode == Mode::kRefined));
      const LocalizationOutcome r = loc->process(frame, synthetic::estimateFrom(e, 2.0, 0.5), *map_);
      SCOPED_TRACE(std::string(toString(mode)) + " at (" + std::to_string(t.p_m.x()) + ", " +
                   std::to_string(t.p_m.y()) + "): " + r.message);
      EXPECT_TRUE(r.lost || r.found);
      if (!r.fix())
      {
        continue;
      }
      EXPECT_EQ(r.status, Status::kRelocalized);
      EXPECT_EQ(r.map_features, map_->size());
      EXPECT_NEAR(r.corrected.x_m, t.p_m.x(), 0.02);
      EXPECT_NEAR(r.corrected.y_m, t.p_m.y(), 0.02);
      EXPECT_NEAR(angleDiff(r.corrected.yaw_rad, t.yaw_rad), 0.0, deg(1.0));
      ++found;
    }
    EXPECT_GE(found, trials - 1) << toString(mode);
  }
}

}  // namespace
}  // namespace localizer
