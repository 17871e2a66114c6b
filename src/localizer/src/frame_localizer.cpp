#include "localizer/localizer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unordered_set>

#include <Eigen/Eigenvalues>
#include <opencv2/flann.hpp>

#include "localizer/kabsch.h"
#include "localizer/map_correction.h"
#include "localizer/rigid_fit.h"
#include "visual_map/floor_geometry.h"

namespace localizer
{
namespace
{
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double wrapAngle(double a)
{
  return std::atan2(std::sin(a), std::cos(a));
}

TranslationRansacParams ransacParams(const LocalizerParams& p)
{
  TranslationRansacParams r;
  r.iterations = p.ransac_iterations;
  r.sample_size = p.ransac_sample_size;
  r.theta_d_m = p.theta_d_m;
  r.inlier_threshold_m = p.inlier_threshold_m;
  // The paper keeps T of the best sample; the refined mode refits on the inliers itself.
  r.refine_with_inliers = false;
  r.seed = p.seed;
  return r;
}

}  // namespace

const char* toString(Mode mode)
{
  return mode == Mode::kPaper ? "paper" : "refined";
}

bool parseMode(const std::string& text, Mode* mode)
{
  if (text == "paper")
  {
    *mode = Mode::kPaper;
    return true;
  }
  if (text == "refined")
  {
    *mode = Mode::kRefined;
    return true;
  }
  return false;
}

const char* toString(Status status)
{
  switch (status)
  {
    case Status::kFix:
      return "fix";
    case Status::kRelocalized:
      return "relocalized";
    case Status::kNoCamera:
      return "no camera_info";
    case Status::kBadFrame:
      return "bad frame";
    case Status::kOutOfOrder:
      return "frame out of order";
    case Status::kBadPose:
      return "bad pose";
    case Status::kBadCovariance:
      return "bad covariance";
    case Status::kLowAltitude:
      return "below min_altitude_m";
    case Status::kMapEmpty:
      return "map empty";
    case Status::kFewFeatures:
      return "few features";
    case Status::kEmptyWindow:
      return "no map cells in window";
    case Status::kFewMatches:
      return "few matches";
    case Status::kLowConfidence:
      return "low confidence";
    case Status::kDegenerate:
      return "degenerate (many-to-one)";
    case Status::kYawTooLarge:
      return "yaw correction too large";
    case Status::kRelocalizationFailed:
      return "lost: relocalization failed";
  }
  return "unknown";
}

void declareParams(ardrone_common::ParamSchema& s, LocalizerParams& p, std::string& mode)
{
  s.add("mode", mode)
      .oneOf({"paper", "refined"})
      .doc("paper: section 3.4 as written; refined: ratio test, rigid refit");
  s.add("min_frame_features", p.min_frame_features).min(1).doc("fewer features on the floor: no attempt");
  s.add("min_altitude_m", p.min_altitude_m).unit("m").min(0.0).doc("lower estimates: no attempt; 0 = off");
  s.add("window_k_sigma", p.window_k_sigma).above(0.0).doc("window margin in sigmas of the estimate");
  s.add("window_min_margin_m", p.window_min_margin_m).unit("m").above(0.0).doc("smallest window margin");
  s.add("window_max_margin_m", p.window_max_margin_m).unit("m").above(0.0).doc("largest margin; beyond: lost");
  s.add("refined_ratio", p.refined_ratio).range(0.0, 1.0).doc("Lowe ratio in refined mode, 0 = off");
  s.add("refined_cross_check", p.refined_cross_check).doc("mutual matches only in refined mode");
  s.add("ransac_iterations", p.ransac_iterations).min(1).doc("translation hypotheses per frame");
  s.add("ransac_sample_size", p.ransac_sample_size).min(1).doc("pairs per hypothesis (the paper: 3)");
  s.add("theta_d_m", p.theta_d_m).unit("m").above(0.0).doc("theta_d of eq. 17 (the paper: 200 mm)");
  s.add("inlier_threshold_m", p.inlier_threshold_m).unit("m").above(0.0).doc("inlier distance to T");
  s.add("min_matches", p.min_matches).min(2).doc("fewer matches: no fix");
  s.add("min_inliers", p.min_inliers).min(2).doc("fewer inliers: no fix");
  s.add("min_distinct_map_features", p.min_distinct_map_features).min(2).doc("many-to-one guard");
  s.add("fix_confidence", p.fix_confidence).max(1.0).doc("c_T above which a fix is made");
  s.add("yaw_confidence", p.yaw_confidence).max(1.0).doc("c_T above which paper mode corrects yaw");
  s.add("max_yaw_correction_rad", p.max_yaw_correction_rad).unit("rad").above(0.0).doc("larger: refused");
  s.add("refined_inlier_threshold_m", p.refined_inlier_threshold_m).unit("m").above(0.0).doc("rigid refit inliers");
  s.add("refined_iterations", p.refined_iterations).min(0).doc("rigid refit passes");
  s.add("refined_min_spread_m", p.refined_min_spread_m).unit("m").above(0.0).doc("spread needed to apply yaw");
  s.add("refined_min_cell_age_s", p.refined_min_cell_age_s)
      .unit("s")
      .min(0.0)
      .doc("refined: try cells mapped this long before the frame first (loop closure); 0 = off");
  s.add("refined_fresh_sigma_yaw_rad", p.refined_fresh_sigma_yaw_rad)
      .unit("rad")
      .min(0.0)
      .doc("refined: yaw sigma floor of fixes on cells younger than refined_min_cell_age_s; 0 = no yaw");
  s.add("min_sigma_xy_m", p.min_sigma_xy_m).unit("m").above(0.0).doc("floor of the fix's sigma x, y");
  s.add("min_sigma_yaw_rad", p.min_sigma_yaw_rad).unit("rad").above(0.0).doc("floor of the fix's sigma yaw");
  s.add("paper_sigma_yaw_rad", p.paper_sigma_yaw_rad).unit("rad").above(0.0).doc("paper mode's yaw sigma");
  s.add("lost_after_failures", p.lost_after_failures).min(1).doc("failed frames in a row before lost");
  s.add("relocalization", p.relocalization).doc("search the whole map while lost");
  s.add("reloc_ratio", p.reloc_ratio).above(0.0).max(1.0).doc("ratio test of the whole-map search");
  s.add("reloc_checks", p.reloc_checks).min(1).doc("FLANN leaves / LSH probes per query");
  s.add("reloc_iterations", p.reloc_iterations).min(1).doc("rigid two-point hypotheses");
  s.add("reloc_inlier_threshold_m", p.reloc_inlier_threshold_m).unit("m").above(0.0).doc("rigid inlier distance");
  s.add("reloc_min_inliers", p.reloc_min_inliers).min(3).doc("inliers a relocalized fix needs");
  s.add("reloc_index_min_age_s", p.reloc_index_min_age_s).unit("s").min(0.0).doc("index rebuild period");
  declareParams(s, p.map_correction);
}

void LocalizerParams::validate() const
{
  LocalizerParams copy = *this;
  std::string mode_name = toString(copy.mode);
  ardrone_common::ParamSchema schema("localizer parameters");
  declareParams(schema, copy, mode_name);
  schema.check();
  if (window_max_margin_m < window_min_margin_m)
  {
    std::ostringstream err;
    err << "localizer parameters: window_max_margin_m (" << window_max_margin_m << ") is below window_min_margin_m ("
        << window_min_margin_m << ")";
    throw ardrone_common::ParamError::withMessage(err.str(), "window_max_margin_m", "below window_min_margin_m");
  }
}

// FLANN index over every map descriptor (kd-trees for float, LSH for binary), rebuilt when the
// map changed and the index is older than reloc_index_min_age_s of frame time.
class Localizer::WholeMapIndex
{
public:
  // Returns the seconds spent building (0 when the index was fresh enough).
  double update(const FeatureMap& map, double stamp_s, double min_age_s)
  {
    const bool stale = !built_ || map.version() != version_;
    if (!stale || (built_ && stamp_s - built_at_s_ < min_age_s && map.format() == format_))
    {
      return 0.0;
    }
    const auto t0 = Clock::now();
    data_ = map.descriptors().clone();
    positions_ = map.positions();
    format_ = map.format();
    if (format_ == DescriptorFormat::kFloat32)
    {
      index_.build(data_, cv::flann::KDTreeIndexParams(4), cvflann::FLANN_DIST_L2);
    }
    else
    {
      index_.build(data_, cv::flann::LshIndexParams(8, 16, 2), cvflann::FLANN_DIST_HAMMING);
    }
    built_ = true;
    version_ = map.version();
    built_at_s_ = stamp_s;
    return secondsSince(t0);
  }

  // Ratio-tested nearest neighbours of every query row: (query row, map row) pairs.
  std::vector<DescriptorMatch> match(const cv::Mat& query, double ratio, int checks)
  {
    std::vector<DescriptorMatch> out;
    if (!built_ || data_.rows < 2 || query.empty())
    {
      return out;
    }
    cv::Mat indices;
    cv::Mat dists;
    index_.knnSearch(query, indices, dists, 2, cv::flann::SearchParams(checks));
    for (int r = 0; r < indices.rows; ++r)
    {
      const int best = indices.at<int>(r, 0);
      const int second = indices.at<int>(r, 1);
      if (best < 0 || best >= data_.rows)
      {
        continue;
      }
      // FLANN's L2 distances are squared; Hamming ones are bit counts.
      double d0 = 0.0;
      double d1 = 0.0;
      if (format_ == DescriptorFormat::kFloat32)
      {
        d0 = std::sqrt(std::max(0.0F, dists.at<float>(r, 0)));
        d1 = std::sqrt(std::max(0.0F, dists.at<float>(r, 1)));
      }
      else
      {
        d0 = static_cast<double>(dists.at<int>(r, 0));
        d1 = static_cast<double>(dists.at<int>(r, 1));
      }
      if (second >= 0 && second < data_.rows && !(d0 < ratio * d1))
      {
        continue;
      }
      out.push_back(DescriptorMatch{r, best, static_cast<float>(d0)});
    }
    return out;
  }

  const std::vector<Eigen::Vector2d>& positions() const
  {
    return positions_;
  }
  DescriptorFormat format() const
  {
    return format_;
  }

private:
  cv::flann::Index index_;
  cv::Mat data_;
  std::vector<Eigen::Vector2d> positions_;
  DescriptorFormat format_ = DescriptorFormat::kFloat32;
  bool built_ = false;
  std::uint64_t version_ = 0;
  double built_at_s_ = 0.0;
};

Localizer::Localizer(const LocalizerParams& params)
    : params_(params), ransac_(ransacParams(params)), rng_(params.seed), index_(std::make_unique<WholeMapIndex>())
{
  params_.validate();
  if (params_.mode == Mode::kRefined && params_.map_correction.enabled)
  {
    corrector_ = std::make_unique<MapCorrector>(params_.map_correction);
  }
}

LocalizationOutcome Localizer::process(const Frame& frame, const PoseEstimate& estimate, FeatureMap* map)
{
  LocalizationOutcome out = process(frame, estimate, *map);
  switch (out.status)
  {
    case Status::kNoCamera:
    case Status::kBadFrame:
    case Status::kOutOfOrder:
    case Status::kBadPose:
    case Status::kBadCovariance:
      return out;
    default:
      break;
  }
  if (corrector_ != nullptr)
  {
    out.correction = corrector_->observe(frame.stamp_s, estimate, out, map);
  }
  return out;
}

Localizer::~Localizer() = default;

bool Localizer::setCamera(const visual_map::CameraIntrinsics& intrinsics, const Eigen::Isometry3d& T_base_camera,
                          std::string* why)
{
  try
  {
    camera_ = std::make_unique<visual_map::PinholeCamera>(intrinsics);
  }
  catch (const std::invalid_argument& e)
  {
    if (why != nullptr)
    {
      *why = e.what();
    }
    return false;
  }
  if (!T_base_camera.matrix().allFinite())
  {
    camera_.reset();
    if (why != nullptr)
    {
      *why = "camera mount is not finite";
    }
    return false;
  }
  T_base_camera_ = T_base_camera;
  return true;
}

void Localizer::reset()
{
  last_stamp_s_.reset();
  failures_ = 0;
  lost_ = false;
}

FloorFeatures Localizer::castToFloor(const Frame& frame, const PoseEstimate& estimate) const
{
  FloorFeatures out;
  if (camera_ == nullptr)
  {
    return out;
  }
  const Eigen::Isometry3d T_world_camera = visual_map::cameraPoseInWorld(
      estimate.roll_rad, estimate.pitch_rad, estimate.yaw_rad, estimate.p_map_base_m, T_base_camera_);
  std::vector<int> rows;
  for (std::size_t i = 0; i < frame.keypoints_px.size(); ++i)
  {
    const visual_map::FloorHit hit = visual_map::pixelToFloor(*camera_, T_world_camera, frame.keypoints_px[i]);
    if (hit.ok())
    {
      out.p_map_m.push_back(hit.p_world_m);
      out.cell_ids.push_back(static_cast<int>(i));
    }
  }
  out.descriptors.create(static_cast<int>(out.cell_ids.size()), frame.descriptors.cols, frame.descriptors.type());
  for (std::size_t i = 0; i < out.cell_ids.size(); ++i)
  {
    frame.descriptors.row(out.cell_ids[i]).copyTo(out.descriptors.row(static_cast<int>(i)));
  }
  return out;
}

std::size_t Localizer::distinctMapRows(const LocalizationOutcome& out, const std::vector<std::size_t>& inliers) const
{
  std::unordered_set<int> rows;
  for (std::size_t i : inliers)
  {
    rows.insert(out.pair_map_row[i]);
  }
  return rows.size();
}

void Localizer::applyRigid(const RigidTransform2d& T, LocalizationOutcome* out) const
{
  const Eigen::Vector2d p(out->estimated.x_m, out->estimated.y_m);
  const Eigen::Vector2d q = T.apply(p);
  out->corrected.x_m = q.x();
  out->corrected.y_m = q.y();
  out->corrected.yaw_rad = wrapAngle(out->estimated.yaw_rad + T.yaw_rad);
  out->translation_m = q - p;
  out->yaw_corrected = true;
  out->yaw_correction_rad = T.yaw_rad;
}

LocalizationOutcome Localizer::process(const Frame& frame, const PoseEstimate& estimate, const FeatureMap& map)
{
  LocalizationOutcome out;
  out.frame_features = frame.keypoints_px.size();
  out.estimated = Pose2d{estimate.p_map_base_m.x(), estimate.p_map_base_m.y(), estimate.yaw_rad};
  out.lost = lost_;
  auto refuse = [&](Status status, const std::string& message)
  {
    out.status = status;
    out.message = message;
    return out;
  };

  // Bad input first: nothing here counts as a failure to localize.
  if (camera_ == nullptr)
  {
    return refuse(Status::kNoCamera, "no camera calibration (camera_info) yet");
  }
  if (!std::isfinite(frame.stamp_s))
  {
    return refuse(Status::kBadFrame, "frame stamp is not finite");
  }
  if (last_stamp_s_ && frame.stamp_s <= *last_stamp_s_)
  {
    std::ostringstream ss;
    ss << "frame at " << frame.stamp_s << " s is not after the last one (" << *last_stamp_s_ << " s): dropped";
    return refuse(Status::kOutOfOrder, ss.str());
  }
  const int expected_type = frame.format == DescriptorFormat::kFloat32 ? CV_32F : CV_8U;
  if (static_cast<std::size_t>(frame.descriptors.rows) != frame.keypoints_px.size() ||
      (!frame.descriptors.empty() && frame.descriptors.type() != expected_type))
  {
    std::ostringstream ss;
    ss << frame.keypoints_px.size() << " keypoints but " << frame.descriptors.rows << " descriptor rows of type "
       << frame.descriptors.type() << " (" << toString(frame.format) << " expected)";
    return refuse(Status::kBadFrame, ss.str());
  }
  if (!frame.descriptors.empty() && !cv::checkRange(frame.descriptors, true))
  {
    return refuse(Status::kBadFrame, "descriptors contain NaN or inf");
  }
  if (!map.empty() && !frame.descriptors.empty() &&
      (map.format() != frame.format || map.descriptorLength() != frame.descriptors.cols))
  {
    std::ostringstream ss;
    ss << "frame descriptors (" << toString(frame.format) << " x " << frame.descriptors.cols
       << ") do not match the map's (" << toString(map.format()) << " x " << map.descriptorLength() << ")";
    return refuse(Status::kBadFrame, ss.str());
  }
  if (!estimate.p_map_base_m.allFinite() || !std::isfinite(estimate.roll_rad) || !std::isfinite(estimate.pitch_rad) ||
      !std::isfinite(estimate.yaw_rad))
  {
    return refuse(Status::kBadPose, "estimated pose is not finite");
  }
  const Eigen::Matrix3d& C = estimate.covariance;
  if (!C.allFinite() || (C - C.transpose()).cwiseAbs().maxCoeff() > 1e-9 * std::max(1.0, C.cwiseAbs().maxCoeff()))
  {
    return refuse(Status::kBadCovariance, "covariance is not finite or not symmetric");
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig_xy(C.topLeftCorner<2, 2>());
  if (eig_xy.eigenvalues().minCoeff() <= 0.0 || !(C(2, 2) > 0.0))
  {
    return refuse(Status::kBadCovariance, "covariance is not positive definite");
  }
  out.sigma_xy_m = std::sqrt(eig_xy.eigenvalues().maxCoeff());
  const double sigma_yaw = std::sqrt(C(2, 2));
  if (params_.min_altitude_m > 0.0 && estimate.p_map_base_m.z() < params_.min_altitude_m)
  {
    last_stamp_s_ = frame.stamp_s;
    std::ostringstream ss;
    ss << "estimate at " << estimate.p_map_base_m.z() << " m, below min_altitude_m (" << params_.min_altitude_m
       << " m)";
    return refuse(Status::kLowAltitude, ss.str());
  }

  auto fail = [&](Status status, const std::string& message)
  {
    ++failures_;
    if (failures_ >= params_.lost_after_failures)
    {
      lost_ = true;
    }
    out.lost = lost_;
    return refuse(status, message);
  };

  auto t0 = Clock::now();
  const FloorFeatures cast = castToFloor(frame, estimate);
  out.times.cast_s = secondsSince(t0);
  out.cast_features = cast.size();
  if (frame.keypoints_px.size() >= static_cast<std::size_t>(params_.min_frame_features) && cast.size() == 0)
  {
    return refuse(Status::kBadPose, "no keypoint ray meets the floor: camera above the horizon or below the floor");
  }
  last_stamp_s_ = frame.stamp_s;
  if (map.empty())
  {
    return refuse(Status::kMapEmpty, "the feature map is empty");
  }
  if (cast.size() < static_cast<std::size_t>(params_.min_frame_features))
  {
    std::ostringstream ss;
    ss << cast.size() << " features on the floor (need " << params_.min_frame_features << ")";
    return fail(Status::kFewFeatures, ss.str());
  }

  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : cast.p_map_m)
  {
    centroid += p / static_cast<double>(cast.size());
  }
  double radius = 0.0;
  for (const Eigen::Vector2d& p : cast.p_map_m)
  {
    radius = std::max(radius, (p - centroid).cwiseAbs().maxCoeff());
  }
  const double wanted_margin = params_.window_k_sigma * (out.sigma_xy_m + radius * sigma_yaw);
  const double margin = std::clamp(wanted_margin, params_.window_min_margin_m, params_.window_max_margin_m);
  out.window_centre_m = centroid;
  out.window_half_extent_m = radius + margin;
  if (wanted_margin > params_.window_max_margin_m && !lost_)
  {
    lost_ = true;
    out.lost = true;
  }

  if (lost_ && params_.relocalization)
  {
    const bool ok = relocalize(cast, map, estimate, frame.stamp_s, &out);
    if (!ok)
    {
      return fail(out.status, out.message);
    }
    return out;
  }
  if (params_.mode == Mode::kRefined && params_.refined_min_cell_age_s > 0.0)
  {
    LocalizationOutcome old_cells = out;
    if (tracking(cast, map, estimate, margin, &old_cells, frame.stamp_s - params_.refined_min_cell_age_s))
    {
      failures_ = 0;
      return old_cells;
    }
  }
  const double fresh_sigma_yaw = params_.mode == Mode::kRefined && params_.refined_min_cell_age_s > 0.0
                                     ? params_.refined_fresh_sigma_yaw_rad
                                     : -1.0;
  if (tracking(cast, map, estimate, margin, &out, std::numeric_limits<double>::infinity(), fresh_sigma_yaw))
  {
    failures_ = 0;
    return out;
  }
  return fail(out.status, out.message);
}

bool Localizer::tracking(const FloorFeatures& cast, const FeatureMap& map, const PoseEstimate& estimate,
                         double /*margin_m*/, LocalizationOutcome* out, double mapped_before_s,
                         double min_sigma_yaw_rad)
{
  (void)estimate;
  auto t0 = Clock::now();
  const FloorFeatures window = map.window(out->window_centre_m, out->window_half_extent_m, mapped_before_s);
  out->times.window_s = secondsSince(t0);
  out->map_features = window.size();
  if (window.size() == 0)
  {
    out->status = Status::kEmptyWindow;
    std::ostringstream ss;
    ss << "no map cells within " << out->window_half_extent_m << " m of (" << out->window_centre_m.x() << ", "
       << out->window_centre_m.y() << ")";
    out->message = ss.str();
    return false;
  }

  t0 = Clock::now();
  MatchingParams mp;
  if (params_.mode == Mode::kRefined)
  {
    mp.ratio = params_.refined_ratio;
    mp.cross_check = params_.refined_cross_check;
  }
  const std::vector<DescriptorMatch> matches = bruteForceMatch(cast.descriptors, window.descriptors, map.format(), mp);
  out->times.match_s = secondsSince(t0);
  out->matches = matches.size();
  for (const DescriptorMatch& m : matches)
  {
    PointPair p;
    p.frame_m = cast.p_map_m[static_cast<std::size_t>(m.query)];
    p.map_m = window.p_map_m[static_cast<std::size_t>(m.train)];
    out->pairs.push_back(p);
    out->pair_keypoint.push_back(cast.cell_ids[static_cast<std::size_t>(m.query)]);
    out->pair_map_row.push_back(window.cell_ids[static_cast<std::size_t>(m.train)]);
  }
  out->inlier.assign(out->pairs.size(), false);
  if (matches.size() < static_cast<std::size_t>(std::max(params_.min_matches, params_.ransac_sample_size)))
  {
    out->status = Status::kFewMatches;
    out->message = std::to_string(matches.size()) + " matches (need " + std::to_string(params_.min_matches) + ")";
    return false;
  }

  t0 = Clock::now();
  const TranslationResult tr = ransac_.estimate(out->pairs);
  out->times.ransac_s = secondsSince(t0);
  out->ransac_iterations = tr.iterations;
  if (!tr.valid)
  {
    out->status = Status::kFewMatches;
    out->message = tr.status;
    return false;
  }
  out->confidence = tr.best.confidence;
  out->sigma_x_m = tr.best.sigma_x_m;
  out->sigma_y_m = tr.best.sigma_y_m;
  out->translation_m = tr.translation_m;
  std::vector<std::size_t> inliers = tr.inliers;

  auto setInliers = [&](const std::vector<std::size_t>& set)
  {
    out->inlier.assign(out->pairs.size(), false);
    for (std::size_t i : set)
    {
      out->inlier[i] = true;
    }
    out->inliers = set.size();
    out->distinct_map_features = distinctMapRows(*out, set);
  };
  setInliers(inliers);

  if (tr.best.confidence < params_.fix_confidence)
  {
    out->status = Status::kLowConfidence;
    std::ostringstream ss;
    ss << "c_T " << tr.best.confidence << " below " << params_.fix_confidence;
    out->message = ss.str();
    return false;
  }
  if (out->distinct_map_features < static_cast<std::size_t>(params_.min_distinct_map_features))
  {
    out->status = Status::kDegenerate;
    std::ostringstream ss;
    ss << inliers.size() << " inliers reach only " << out->distinct_map_features << " distinct map features (need "
       << params_.min_distinct_map_features << ")";
    out->message = ss.str();
    return false;
  }
  if (inliers.size() < static_cast<std::size_t>(params_.min_inliers))
  {
    out->status = Status::kLowConfidence;
    out->message = std::to_string(inliers.size()) + " inliers (need " + std::to_string(params_.min_inliers) + ")";
    return false;
  }

  const Eigen::Vector2d p_est(out->estimated.x_m, out->estimated.y_m);
  out->corrected = out->estimated;
  out->covariance.setZero();
  t0 = Clock::now();
  if (params_.mode == Mode::kPaper)
  {
    out->corrected.x_m = p_est.x() + tr.translation_m.x();
    out->corrected.y_m = p_est.y() + tr.translation_m.y();
    out->covariance(0, 0) = std::pow(std::max(tr.best.sigma_x_m, params_.min_sigma_xy_m), 2);
    out->covariance(1, 1) = std::pow(std::max(tr.best.sigma_y_m, params_.min_sigma_xy_m), 2);
    out->covariance(2, 2) = kUnmeasuredVariance;
    if (tr.best.confidence >= params_.yaw_confidence)
    {
      const RigidTransform2d k = kabsch2d(out->pairs, inliers);
      if (k.valid)
      {
        if (std::abs(k.yaw_rad) > params_.max_yaw_correction_rad)
        {
          out->times.kabsch_s = secondsSince(t0);
          out->status = Status::kYawTooLarge;
          out->message = "Kabsch yaw " + std::to_string(k.yaw_rad) + " rad beyond max_yaw_correction_rad";
          return false;
        }
        applyRigid(k, out);
        out->covariance(2, 2) = std::pow(std::max(params_.paper_sigma_yaw_rad, params_.min_sigma_yaw_rad), 2);
      }
    }
  }
  else
  {
    // Least-squares rigid refit on all inliers: the RANSAC's translation inliers seed it, the
    // refit re-selects them under the rigid model.
    std::vector<std::size_t> refit = rigidInliers(
        out->pairs,
        [&]
        {
          RigidTransform2d T;
          T.valid = true;
          T.centre_to_m = tr.translation_m;
          return T;
        }(),
        params_.inlier_threshold_m);
    RigidTransform2d k =
        refineRigid(out->pairs, &refit, params_.refined_inlier_threshold_m, params_.refined_iterations);
    double spread = 0.0;
    if (k.valid)
    {
      for (std::size_t i : refit)
      {
        spread = std::max(spread, (out->pairs[i].frame_m - k.centre_from_m).norm());
      }
    }
    if (k.valid && refit.size() >= static_cast<std::size_t>(params_.min_inliers))
    {
      setInliers(refit);
      if (out->distinct_map_features < static_cast<std::size_t>(params_.min_distinct_map_features))
      {
        out->times.kabsch_s = secondsSince(t0);
        out->status = Status::kDegenerate;
        out->message =
            "refit inliers reach only " + std::to_string(out->distinct_map_features) + " distinct map features";
        return false;
      }
      if (std::abs(k.yaw_rad) > params_.max_yaw_correction_rad)
      {
        out->times.kabsch_s = secondsSince(t0);
        out->status = Status::kYawTooLarge;
        out->message = "refit yaw " + std::to_string(k.yaw_rad) + " rad beyond max_yaw_correction_rad";
        return false;
      }
      Eigen::Matrix3d cov = rigidFitCovariance(out->pairs, refit, k, p_est);
      // The yaw sigma's floor: min_sigma_yaw_rad, or the caller's (fresh cells; 0 = no yaw).
      const double sigma_yaw_floor = min_sigma_yaw_rad < 0.0 ? params_.min_sigma_yaw_rad : min_sigma_yaw_rad;
      if (spread >= params_.refined_min_spread_m && sigma_yaw_floor > 0.0)
      {
        applyRigid(k, out);
        cov(2, 2) = std::max(cov(2, 2), sigma_yaw_floor * sigma_yaw_floor);
      }
      else
      {
        // Too compact for a trustworthy rotation, or a yaw not to be taken: translation of the refit
        // centroid only.
        const Eigen::Vector2d t = k.centre_to_m - k.centre_from_m;
        out->corrected.x_m = p_est.x() + t.x();
        out->corrected.y_m = p_est.y() + t.y();
        out->translation_m = t;
        cov(2, 2) = kUnmeasuredVariance;
      }
      const double floor_xy = params_.min_sigma_xy_m * params_.min_sigma_xy_m;
      cov(0, 0) = std::max(cov(0, 0), floor_xy);
      cov(1, 1) = std::max(cov(1, 1), floor_xy);
      out->covariance = cov;
    }
    else
    {
      out->times.kabsch_s = secondsSince(t0);
      out->status = Status::kLowConfidence;
      out->message = "rigid refit kept " + std::to_string(refit.size()) + " inliers (need " +
                     std::to_string(params_.min_inliers) + ")";
      return false;
    }
  }
  out->times.kabsch_s = secondsSince(t0);
  out->status = Status::kFix;
  std::ostringstream ss;
  ss << out->inliers << " inliers of " << out->matches << ", c_T " << out->confidence;
  out->message = ss.str();
  return true;
}

bool Localizer::relocalize(const FloorFeatures& cast, const FeatureMap& map, const PoseEstimate& estimate,
                           double stamp_s, LocalizationOutcome* out)
{
  (void)estimate;
  const auto t0 = Clock::now();
  out->times.index_build_s = index_->update(map, stamp_s, params_.reloc_index_min_age_s);
  out->map_features = index_->positions().size();
  if (index_->format() != map.format())
  {
    out->times.relocalization_s = secondsSince(t0);
    out->status = Status::kRelocalizationFailed;
    out->message = "whole-map index not built for this descriptor format yet";
    return false;
  }
  const std::vector<DescriptorMatch> matches =
      index_->match(cast.descriptors, params_.reloc_ratio, params_.reloc_checks);
  out->matches = matches.size();
  for (const DescriptorMatch& m : matches)
  {
    PointPair p;
    p.frame_m = cast.p_map_m[static_cast<std::size_t>(m.query)];
    p.map_m = index_->positions()[static_cast<std::size_t>(m.train)];
    out->pairs.push_back(p);
    out->pair_keypoint.push_back(cast.cell_ids[static_cast<std::size_t>(m.query)]);
    out->pair_map_row.push_back(m.train);
  }
  out->inlier.assign(out->pairs.size(), false);
  RigidRansacParams rp;
  rp.iterations = params_.reloc_iterations;
  rp.inlier_threshold_m = params_.reloc_inlier_threshold_m;
  const RigidRansacResult r = rigidRansac(out->pairs, rp, &rng_);
  out->times.relocalization_s = secondsSince(t0);
  out->ransac_iterations = r.iterations;
  if (!r.valid)
  {
    out->status = Status::kRelocalizationFailed;
    out->message = "whole-map search: " + r.status;
    return false;
  }
  for (std::size_t i : r.inliers)
  {
    out->inlier[i] = true;
  }
  out->inliers = r.inliers.size();
  out->distinct_map_features = distinctMapRows(*out, r.inliers);
  if (r.inliers.size() < static_cast<std::size_t>(params_.reloc_min_inliers) ||
      out->distinct_map_features < static_cast<std::size_t>(params_.min_distinct_map_features))
  {
    out->status = Status::kRelocalizationFailed;
    std::ostringstream ss;
    ss << "whole-map search: " << r.inliers.size() << " inliers on " << out->distinct_map_features
       << " distinct map features (need " << params_.reloc_min_inliers << ")";
    out->message = ss.str();
    return false;
  }
  applyRigid(r.transform, out);
  const Eigen::Vector2d p_est(out->estimated.x_m, out->estimated.y_m);
  Eigen::Matrix3d cov = rigidFitCovariance(out->pairs, r.inliers, r.transform, p_est);
  cov(0, 0) = std::max(cov(0, 0), params_.min_sigma_xy_m * params_.min_sigma_xy_m);
  cov(1, 1) = std::max(cov(1, 1), params_.min_sigma_xy_m * params_.min_sigma_xy_m);
  cov(2, 2) = std::max(cov(2, 2), params_.min_sigma_yaw_rad * params_.min_sigma_yaw_rad);
  out->covariance = cov;
  out->confidence = 1.0;
  // Found again once the estimate itself agrees with the map: the correction fits the window
  // the estimate's covariance gives (the EKF has taken the fixes).
  const double margin =
      std::clamp(params_.window_k_sigma * out->sigma_xy_m, params_.window_min_margin_m, params_.window_max_margin_m);
  const bool agrees =
      out->translation_m.norm() < margin && std::abs(out->yaw_correction_rad) < params_.max_yaw_correction_rad;
  out->status = agrees ? Status::kFix : Status::kRelocalized;
  std::ostringstream ss;
  ss << "whole-map search: " << out->inliers << " inliers of " << out->matches << ", moved "
     << out->translation_m.norm() << " m, " << out->yaw_correction_rad << " rad";
  out->message = ss.str();
  if (agrees)
  {
    lost_ = false;
    failures_ = 0;
    out->found = true;
    out->lost = false;
  }
  else
  {
    // A consistent relocalized fix is not a failure: wait for the EKF to take it.
    failures_ = 0;
    out->lost = true;
  }
  return true;
}

}  // namespace localizer
