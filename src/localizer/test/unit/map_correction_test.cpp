#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "localizer/feature_map.h"
#include "localizer/localizer.h"
#include "localizer/map_correction.h"

namespace localizer
{
namespace
{
// A mapping flight simulated at the level of the map: the drone flies a 4 m x 2 m rectangle at
// 0.5 m/s, 20 frames a second, yaw 0. The estimate drifts in yaw at `drift_radps` (the position
// error follows: each step is taken along the drifted heading), as the fixes against freshly mapped
// cells do while mapping. Each frame maps 4 floor points near the drone where the estimate puts them;
// its fix is the estimate itself against cells a few frames old (visual odometry), and, once the drone
// is back over the start after the loop, against the cells mapped there first (a loop closure): the
// pose those cells imply.
struct Flight
{
  double drift_radps = 0.002;
  bool close_loop = true;
  int outlier_frame = -1;  // this loop frame's fix is displaced by outlier_offset_m
  Eigen::Vector2d outlier_offset_m = Eigen::Vector2d(0.3, 0.0);
  double loop_fix_offset_m = 0.0;  // every loop fix off by this in x
  bool loop_yaw = true;            // the loop fixes' yaw is exact here: use it
};

struct Truth
{
  std::vector<Eigen::Vector2d> cell_truth;  // per map row
  double rms_before_m = 0.0;
  double rms_after_m = 0.0;
  double max_move_m = 0.0;
  std::size_t loops = 0;
  std::size_t refused = 0;
  std::size_t optimizations = 0;
  std::size_t refused_optimizations = 0;
  std::vector<Eigen::Vector2d> positions_after;
};

Eigen::Vector2d truePosition(double s)  // arc length along the rectangle, starting at (0, 0)
{
  const double L = 12.0;
  s = std::fmod(s, L);
  if (s < 4.0)
    return Eigen::Vector2d(s, 0.0);
  if (s < 6.0)
    return Eigen::Vector2d(4.0, s - 4.0);
  if (s < 10.0)
    return Eigen::Vector2d(4.0 - (s - 6.0), 2.0);
  return Eigen::Vector2d(0.0, 2.0 - (s - 10.0));
}

Truth fly(const Flight& f, MapCorrectionParams params = MapCorrectionParams())
{
  params.enabled = true;
  params.loop_yaw = f.loop_yaw;
  MapCorrector corrector(params);
  FeatureMap map(1.0);
  Truth t;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> spot(-0.25, 0.25);
  const double dt = 0.05;
  const double speed = 0.5;
  const int loop_frames = static_cast<int>(12.0 / speed / dt);  // back at the start
  const int frames = loop_frames + 40;                          // 2 s over the start again
  Eigen::Vector3d est(0.0, 0.0, 0.0);
  int cell_id = 0;
  std::vector<int> first_rows_frame;  // frame index of each row
  for (int k = 0; k < frames; ++k)
  {
    const double stamp = 1.0 + k * dt;
    const Eigen::Vector2d p_true = truePosition(speed * k * dt);
    if (k > 0)
    {
      const Eigen::Vector2d step = p_true - truePosition(speed * (k - 1) * dt);
      est.z() += f.drift_radps * dt;
      const double c = std::cos(est.z()), s = std::sin(est.z());
      est.head<2>() += Eigen::Vector2d(c * step.x() - s * step.y(), s * step.x() + c * step.y());
    }
    const bool over_start = k >= loop_frames;
    PoseEstimate e;
    e.p_map_base_m = Eigen::Vector3d(est.x(), est.y(), 1.0);
    e.yaw_rad = est.z();
    e.covariance = Eigen::Vector3d(1e-4, 1e-4, 2.5e-5).asDiagonal();

    LocalizationOutcome out;
    out.status = Status::kFix;
    out.estimated = Pose2d{est.x(), est.y(), est.z()};
    out.covariance = Eigen::Vector3d(1e-4, 1e-4, 2.5e-5).asDiagonal();
    std::vector<int> rows;
    if (!over_start && k >= 6)
    {
      // Visual odometry: the cells of frame k - 5, the fix agrees with the estimate.
      for (std::size_t r = 0; r < first_rows_frame.size(); ++r)
        if (first_rows_frame[r] == k - 5)
          rows.push_back(static_cast<int>(r));
      out.corrected = out.estimated;
    }
    else if (over_start && f.close_loop)
    {
      // Loop closure: the cells frame j mapped at the same true place; the fix is the pose they imply
      // (frame j's estimate error carried over to the true pose now).
      const int j = k - loop_frames;
      for (std::size_t r = 0; r < first_rows_frame.size(); ++r)
        if (first_rows_frame[r] == j)
          rows.push_back(static_cast<int>(r));
      // A perfect match puts frame k where frame j's cells say it is: frame j's pose as its cells
      // are placed now.
      Pose2d pose_j;
      EXPECT_TRUE(corrector.pose(1.0 + j * dt, &pose_j));
      const Eigen::Vector2d fix_p(pose_j.x_m, pose_j.y_m);
      const double fix_yaw = pose_j.yaw_rad;
      out.corrected = Pose2d{fix_p.x() + f.loop_fix_offset_m, fix_p.y(), fix_yaw};
      if (k - loop_frames == f.outlier_frame)
      {
        out.corrected.x_m += f.outlier_offset_m.x();
        out.corrected.y_m += f.outlier_offset_m.y();
      }
    }
    else
    {
      out.status = Status::kLowConfidence;
    }
    for (int r : rows)
    {
      out.pairs.push_back(PointPair{});
      out.pair_map_row.push_back(r);
      out.inlier.push_back(true);
    }
    out.inliers = rows.size();
    const MapCorrectionStep step = corrector.observe(stamp, e, out, &map);
    t.loops += step.loop ? 1 : 0;
    t.refused += step.loop_refused ? 1 : 0;
    t.max_move_m = std::max(t.max_move_m, step.max_cell_move_m);
    if (over_start)
    {
      // The EKF takes the fix (gain 1/2: its covariance equals the fix's), unless it is as far off as
      // the corrector's gate (the EKF's own gate refuses it too).
      if (out.fix() && !step.loop_refused)
      {
        est.x() += 0.5 * (out.corrected.x_m - est.x());
        est.y() += 0.5 * (out.corrected.y_m - est.y());
        est.z() += 0.5 * (out.corrected.yaw_rad - est.z());
      }
      continue;  // the floor there is mapped already
    }
    // The frame's own cells: true points near the drone, cast with the estimate.
    std::vector<Eigen::Vector2i> cells;
    std::vector<Eigen::Vector2d> positions;
    std::vector<float> responses;
    cv::Mat desc(4, 4, CV_32F, cv::Scalar(0.0F));
    for (int i = 0; i < 4; ++i)
    {
      const Eigen::Vector2d local(spot(rng), spot(rng));  // true offset from the drone (yaw 0)
      const Eigen::Vector2d truth = p_true + local;
      const double c = std::cos(est.z()), s = std::sin(est.z());
      positions.emplace_back(est.x() + c * local.x() - s * local.y(), est.y() + s * local.x() + c * local.y());
      cells.emplace_back(cell_id++, 0);
      responses.push_back(1.0F);
      t.cell_truth.push_back(truth);
      first_rows_frame.push_back(k);
      desc.at<float>(i, 0) = static_cast<float>(cell_id);
    }
    std::string why;
    if (!map.upsert(DescriptorFormat::kFloat32, 0.1, cells, positions, responses, desc, &why, stamp))
      ADD_FAILURE() << why;
  }
  // Mapping over: frames go on without new cells until the graph freezes.
  for (int k = frames; k < frames + 100 && !corrector.frozen(); ++k)
  {
    PoseEstimate e;
    e.p_map_base_m = Eigen::Vector3d(est.x(), est.y(), 1.0);
    e.yaw_rad = est.z();
    LocalizationOutcome out;
    out.status = Status::kLowConfidence;
    corrector.observe(1.0 + k * dt, e, out, &map);
  }
  EXPECT_TRUE(corrector.frozen());
  double before = 0.0;
  double after = 0.0;
  for (std::size_t r = 0; r < map.size(); ++r)
  {
    before += (map.mappedPosition(r) - t.cell_truth[r]).squaredNorm();
    after += (map.positions()[r] - t.cell_truth[r]).squaredNorm();
    t.positions_after.push_back(map.positions()[r]);
  }
  t.rms_before_m = std::sqrt(before / static_cast<double>(map.size()));
  t.rms_after_m = std::sqrt(after / static_cast<double>(map.size()));
  t.optimizations = corrector.optimizations();
  t.refused_optimizations = corrector.refusedOptimizations();
  return t;
}

}  // namespace

TEST(MapCorrection, LoopClosureCorrectsTheYawDriftOfTheMap)
{
  Flight f;
  const Truth t = fly(f);
  EXPECT_GT(t.loops, 30u);
  EXPECT_EQ(t.refused, 0u);
  EXPECT_GE(t.optimizations, 1u);
  // 2 mrad/s over a 24 s loop: 48 mrad of yaw and up to ~10 cm of position in the map as mapped.
  EXPECT_GT(t.rms_before_m, 0.04);
  EXPECT_LT(t.rms_after_m, 0.3 * t.rms_before_m);
  EXPECT_LT(t.rms_after_m, 0.015);
  std::printf(
      "map RMS error: %.1f mm as mapped, %.1f mm corrected (%zu loop closures, %zu optimizations, "
      "largest move %.1f mm)\n",
      1e3 * t.rms_before_m, 1e3 * t.rms_after_m, t.loops, t.optimizations, 1e3 * t.max_move_m);
  // The default, x, y only: the 1 m of closure along one side constrains the yaw less.
  Flight xy;
  xy.loop_yaw = false;
  const Truth u = fly(xy);
  EXPECT_LT(u.rms_after_m, 0.8 * u.rms_before_m);
  std::printf("x, y loop edges only: %.1f mm corrected\n", 1e3 * u.rms_after_m);
}

TEST(MapCorrection, NothingMovesWithoutALoopClosure)
{
  Flight f;
  f.close_loop = false;
  const Truth t = fly(f);
  EXPECT_EQ(t.loops, 0u);
  EXPECT_EQ(t.optimizations, 0u);
  EXPECT_DOUBLE_EQ(t.rms_after_m, t.rms_before_m);
  EXPECT_EQ(t.max_move_m, 0.0);
}

TEST(MapCorrection, AnOutlierLoopClosureDoesNotWreckTheMap)
{
  Flight clean;
  const Truth ref = fly(clean);
  // One wrong loop fix, 0.3 m off (inside the gate), among the good ones: Huber bounds its pull.
  Flight one_bad;
  one_bad.outlier_frame = 0;
  const Truth bad = fly(one_bad);
  EXPECT_LT(bad.rms_after_m, 0.5 * bad.rms_before_m);
  EXPECT_LT(bad.rms_after_m, ref.rms_after_m + 0.01);
  // A fix 1 m off is refused by the gate and changes nothing.
  Flight far;
  far.outlier_frame = 3;
  far.outlier_offset_m = Eigen::Vector2d(0.0, 1.0);
  const Truth gated = fly(far);
  EXPECT_EQ(gated.refused, 1u);
  EXPECT_NEAR(gated.rms_after_m, ref.rms_after_m, 1e-3);
  std::printf("one 0.3 m outlier: %.1f mm (clean %.1f mm); 1 m outlier refused: %.1f mm\n", 1e3 * bad.rms_after_m,
              1e3 * ref.rms_after_m, 1e3 * gated.rms_after_m);
}

// max_cell_move_m: an optimization asking to move a cell further is refused and the map stays as
// mapped; above the largest move (115 mm here) the same flight is corrected as by default.
TEST(MapCorrection, AnOptimizationMovingCellsTooFarIsRefused)
{
  Flight f;
  MapCorrectionParams tight;
  tight.loop_yaw = true;
  tight.max_cell_move_m = 0.05;
  const Truth t = fly(f, tight);
  EXPECT_GT(t.loops, 30u);
  EXPECT_GE(t.refused_optimizations, 1u);
  EXPECT_EQ(t.optimizations, 0u);
  EXPECT_DOUBLE_EQ(t.rms_after_m, t.rms_before_m);
  MapCorrectionParams loose = tight;
  loose.max_cell_move_m = 0.2;
  const Truth u = fly(f, loose);
  EXPECT_EQ(u.refused_optimizations, 0u);
  EXPECT_LT(u.rms_after_m, 0.015);
}

TEST(MapCorrection, ParametersAreValidated)
{
  MapCorrectionParams p;
  p.loop_min_age_s = 0.0;
  EXPECT_THROW(MapCorrector{p}, std::invalid_argument);
  p = MapCorrectionParams();
  p.iterations = 0;
  EXPECT_THROW(MapCorrector{p}, std::invalid_argument);
  // Paper mode never corrects the map, whatever the key says.
  LocalizerParams lp;
  lp.mode = Mode::kPaper;
  lp.map_correction.enabled = true;
  EXPECT_EQ(Localizer(lp).mapCorrector(), nullptr);
  lp.mode = Mode::kRefined;
  EXPECT_NE(Localizer(lp).mapCorrector(), nullptr);
}

}  // namespace localizer
