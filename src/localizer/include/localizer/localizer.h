#ifndef LOCALIZER_LOCALIZER_H
#define LOCALIZER_LOCALIZER_H

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "ardrone_common/param_schema.h"
#include "localizer/descriptor_matching.h"
#include "localizer/feature_map.h"
#include "localizer/kabsch.h"
#include "localizer/map_correction_params.h"
#include "localizer/point_pair.h"
#include "localizer/translation_ransac.h"
#include "visual_map/camera_model.h"

namespace localizer
{
// kPaper: section 3.4 as written: nearest-neighbour matching (eq. 11), the 3-pair translation
// RANSAC (eq. 13-17) whose best sample gives T, a fix when c_T passes fix_confidence, Kabsch on
// the inliers when c_T passes yaw_confidence, covariance from eq. 15-16.
// kRefined: ratio test and/or cross-check, the same RANSAC, then a least-squares rigid refit
// (x, y, yaw) on all inliers, a fix decided by the inlier count, covariance from the inlier
// residuals (rigidFitCovariance).
enum class Mode
{
  kPaper,
  kRefined
};

const char* toString(Mode mode);
// "paper" or "refined"; false for anything else.
bool parseMode(const std::string& text, Mode* mode);

// Variance written for a component the fix does not measure (the EKF ignores components at or
// above its unused_variance, 1e3 by default).
constexpr double kUnmeasuredVariance = 1.0e6;

struct LocalizerParams
{
  Mode mode = Mode::kRefined;  // the default since it beat paper (README, Figures)

  int min_frame_features = 8;  // fewer features cast to the floor: no attempt
  // Frames taken with base_link lower than this above the floor (m, the estimate's z) are not
  // matched (kLowAltitude, not a failure): during take-off the footprint is small and the
  // altitude changes fast, and fixes there turned the estimate's yaw. 0 = off.
  double min_altitude_m = 0.0;

  // Search window (a square centred on the cast frame features): half extent = radius of the
  // frame's footprint + margin, margin = window_k_sigma * (sigma_xy + radius * sigma_yaw) from
  // the estimate's covariance, clamped to [window_min_margin_m, window_max_margin_m].
  double window_k_sigma = 3.0;
  double window_min_margin_m = 0.25;
  double window_max_margin_m = 2.0;

  // Matching (kRefined only; kPaper always takes the plain nearest neighbour).
  double refined_ratio = 0.8;  // Lowe's ratio, 0 = off
  bool refined_cross_check = false;

  // Translation RANSAC (eq. 13-17).
  int ransac_iterations = 4000;  // the paper: "a great number"; 1000 take ~0.1 ms
  int ransac_sample_size = 3;
  double theta_d_m = 0.2;
  double inlier_threshold_m = 0.05;
  std::uint64_t seed = 1;

  int min_matches = 6;
  int min_inliers = 6;
  // Degenerate-case guard (the paper's many frame features matched to one map feature): the
  // inliers must reach this many distinct map features, or there is no fix.
  int min_distinct_map_features = 5;

  double fix_confidence = 0.8;   // c_T above which kPaper fixes
  double yaw_confidence = 0.95;  // c_T above which kPaper corrects yaw with Kabsch
  // A tracking yaw correction beyond this is refused (the translation model needs a small yaw error).
  double max_yaw_correction_rad = 0.2;

  // kRefined: the rigid refit's inlier threshold and passes; a refit yaw is applied when the
  // inliers span at least refined_min_spread_m (else the fix is translation only).
  double refined_inlier_threshold_m = 0.03;
  int refined_iterations = 3;
  double refined_min_spread_m = 0.1;
  // kRefined: loop closure while mapping. When > 0, a frame is first matched against only the
  // window's cells mapped at least this long (s) before it; a fix from them is taken, otherwise
  // the whole window is tried. Fixes against cells a few frames old only confirm the estimate's
  // own drift; older cells (an earlier pass over the same floor) correct it. 0 = off.
  double refined_min_cell_age_s = 10.0;
  // kRefined: floor of the yaw sigma of a fix on cells younger than refined_min_cell_age_s (the
  // fallback when the old cells alone gave none: tracking against the map being built; rad). Those
  // cells carry the estimate's own yaw of a few frames before, so their yaw is visual odometry's.
  // 0 = such fixes give x, y only (the centroid's translation). Fixes on old cells and the
  // localizing rounds keep min_sigma_yaw_rad.
  double refined_fresh_sigma_yaw_rad = 0.005;

  // Covariance floors of a fix (the inlier spread does not see the map's own error), and
  // kPaper's yaw sigma when it corrects yaw.
  double min_sigma_xy_m = 0.01;
  double min_sigma_yaw_rad = 0.005;
  double paper_sigma_yaw_rad = 0.02;

  // Lost: after lost_after_failures frames in a row without a fix, or when the margin the
  // covariance asks for exceeds window_max_margin_m. While lost (and relocalization is on),
  // frames are matched against the whole map.
  int lost_after_failures = 15;
  bool relocalization = true;
  double reloc_ratio = 0.8;
  int reloc_checks = 64;  // FLANN leaves visited per query (kd-tree) / probes (LSH)
  int reloc_iterations = 1000;
  double reloc_inlier_threshold_m = 0.04;
  int reloc_min_inliers = 12;
  // Rebuild the whole-map index at most this often while the map keeps changing (s of frame time).
  double reloc_index_min_age_s = 2.0;

  // kRefined: correct the map being built after loop closures (MapCorrector, map_correction.h).
  MapCorrectionParams map_correction;

  // Throws std::invalid_argument (ardrone_common::ParamError) naming the first bad value: the
  // ranges of declareParams(), then window_max_margin_m >= window_min_margin_m.
  void validate() const;
};

// Declares the core's keys of config/localizer.yaml (types, units, ranges, meaning) bound to the
// fields of p; the mode is bound as its name to *mode ("paper" or "refined").
void declareParams(ardrone_common::ParamSchema& s, LocalizerParams& p, std::string& mode);

// A bottom-camera frame: keypoint centres in raw (distorted) pixels and their descriptors, one
// row per keypoint (CV_32F for kFloat32, CV_8U for kBinary).
struct Frame
{
  double stamp_s = 0.0;
  std::vector<Eigen::Vector2d> keypoints_px;
  cv::Mat descriptors;
  DescriptorFormat format = DescriptorFormat::kFloat32;
};

// The EKF's pose of base_link in map at the frame's stamp, and its covariance over (x, y, yaw)
// in m^2, rad^2.
struct PoseEstimate
{
  Eigen::Vector3d p_map_base_m = Eigen::Vector3d::Zero();
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity() * 0.01;
};

struct Pose2d
{
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

enum class Status
{
  kFix,                   // tracking fix (window around the estimate)
  kRelocalized,           // fix from the whole-map search while lost
  kNoCamera,              // no camera calibration yet
  kBadFrame,              // descriptor rows/type/width disagree with the keypoints or the map, or NaN
  kOutOfOrder,            // stamp not after the last accepted frame's
  kBadPose,               // non-finite pose, or the camera cannot see the floor
  kBadCovariance,         // covariance NaN, not symmetric or not positive definite
  kLowAltitude,           // the estimate is below min_altitude_m (take-off, landing)
  kMapEmpty,              // no map yet
  kFewFeatures,           // too few features cast to the floor
  kEmptyWindow,           // no map cell inside the window
  kFewMatches,            // too few descriptor matches
  kLowConfidence,         // c_T below fix_confidence (kPaper) or too few inliers
  kDegenerate,            // inliers reach too few distinct map features (many-to-one)
  kYawTooLarge,           // the fit asks for a yaw correction beyond max_yaw_correction_rad
  kRelocalizationFailed,  // lost, and the whole-map search found nothing consistent
};

const char* toString(Status status);

// Wall time spent in each stage of one frame (s).
struct StageTimes
{
  double cast_s = 0.0;
  double window_s = 0.0;
  double match_s = 0.0;
  double ransac_s = 0.0;
  double kabsch_s = 0.0;
  double relocalization_s = 0.0;  // index build + search + rigid RANSAC, when lost
  double index_build_s = 0.0;     // part of relocalization_s
};

struct LocalizationOutcome
{
  Status status = Status::kNoCamera;
  std::string message;

  bool fix() const
  {
    return status == Status::kFix || status == Status::kRelocalized;
  }

  bool lost = false;   // the localizer is lost after this frame
  bool found = false;  // this frame ended a lost spell

  std::size_t frame_features = 0;  // keypoints in the frame
  std::size_t cast_features = 0;   // of them, cast to the floor
  std::size_t map_features = 0;    // map features searched (window, or the whole map when lost)
  std::size_t matches = 0;
  std::size_t inliers = 0;
  std::size_t distinct_map_features = 0;  // among the inliers
  int ransac_iterations = 0;

  double confidence = 0.0;                                  // c_T of T_best (eq. 17)
  Eigen::Vector2d translation_m = Eigen::Vector2d::Zero();  // applied to the position
  double sigma_x_m = 0.0;                                   // eq. 15 of T_best
  double sigma_y_m = 0.0;                                   // eq. 16
  bool yaw_corrected = false;
  double yaw_correction_rad = 0.0;

  Pose2d estimated;
  Pose2d corrected;                                      // valid when fix()
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // of corrected (x, y, yaw); valid when fix()

  Eigen::Vector2d window_centre_m = Eigen::Vector2d::Zero();
  double window_half_extent_m = 0.0;
  double sigma_xy_m = 0.0;  // from the estimate's covariance (largest axis)

  // The matches (frame end cast with the estimate, map end), with the keypoint and map row each
  // came from, and whether it is an inlier of the fix.
  PointPairs pairs;
  std::vector<int> pair_keypoint;
  std::vector<int> pair_map_row;
  std::vector<bool> inlier;

  StageTimes times;

  MapCorrectionStep correction;  // what the map correction did after this frame (process() with a map pointer)
};

// Frame-to-map localization of section 3.4, with the lost/found logic. One instance per camera
// stream; frames must come in stamp order. Not thread-safe.
class MapCorrector;

class Localizer
{
public:
  // Throws std::invalid_argument when params.validate() does.
  explicit Localizer(const LocalizerParams& params);
  ~Localizer();

  // The bottom camera and its mount T_base_camera. Returns false (and why) for bad intrinsics.
  bool setCamera(const visual_map::CameraIntrinsics& intrinsics, const Eigen::Isometry3d& T_base_camera,
                 std::string* why);
  bool hasCamera() const
  {
    return camera_ != nullptr;
  }

  // One frame against `map` with the estimate at the frame's stamp.
  LocalizationOutcome process(const Frame& frame, const PoseEstimate& estimate, const FeatureMap& map);
  // The same, then, in kRefined with map_correction.enabled, the map correction (MapCorrector) on
  // *map: after a loop closure the cells of the map being built move. Call before merging the
  // frame's own cells.
  LocalizationOutcome process(const Frame& frame, const PoseEstimate& estimate, FeatureMap* map);
  // The map correction, when on (nullptr otherwise).
  const MapCorrector* mapCorrector() const
  {
    return corrector_.get();
  }

  // Forget the lost/found history and the last stamp (after a map change or a time jump).
  void reset();

  bool lost() const
  {
    return lost_;
  }
  int consecutiveFailures() const
  {
    return failures_;
  }
  const LocalizerParams& params() const
  {
    return params_;
  }

  // Frame keypoints cast to the floor (eq. 5-6) through the pose; rows whose ray misses the floor
  // are left out, `keypoint` tells which keypoint each output came from. Needs a camera.
  FloorFeatures castToFloor(const Frame& frame, const PoseEstimate& estimate) const;

private:
  class WholeMapIndex;

  bool tracking(const FloorFeatures& cast, const FeatureMap& map, const PoseEstimate& estimate, double margin_m,
                LocalizationOutcome* out, double mapped_before_s, double min_sigma_yaw_rad = -1.0);
  bool relocalize(const FloorFeatures& cast, const FeatureMap& map, const PoseEstimate& estimate, double stamp_s,
                  LocalizationOutcome* out);
  void applyRigid(const RigidTransform2d& T, LocalizationOutcome* out) const;
  std::size_t distinctMapRows(const LocalizationOutcome& out, const std::vector<std::size_t>& inliers) const;

  LocalizerParams params_;
  std::unique_ptr<visual_map::PinholeCamera> camera_;
  Eigen::Isometry3d T_base_camera_ = Eigen::Isometry3d::Identity();
  TranslationRansac ransac_;
  std::mt19937_64 rng_;
  std::unique_ptr<WholeMapIndex> index_;
  std::unique_ptr<MapCorrector> corrector_;
  std::optional<double> last_stamp_s_;
  int failures_ = 0;
  bool lost_ = false;
};

}  // namespace localizer

#endif  // LOCALIZER_LOCALIZER_H
