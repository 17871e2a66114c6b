#ifndef LOCALIZER_MAP_CORRECTION_PARAMS_H
#define LOCALIZER_MAP_CORRECTION_PARAMS_H

#include <cstddef>

#include "ardrone_common/param_schema.h"

namespace localizer
{
// Map correction after a loop closure (past the paper): while the map is being built, every frame
// the localizer sees is a node of a 2-D pose graph (x, y, yaw). Odometry edges join consecutive
// frames (the EKF's motion between them, the expected effect of the fix the EKF fused removed);
// every fix is an edge to the frame that mapped most of its inlier cells (the anchor). A fix whose
// anchor is at least loop_min_age_s older is a loop closure: the graph is optimized (Gauss-Newton,
// Huber-weighted fix edges, gated loop edges) and each frame's cells are re-cast with its corrected
// pose (moved by the rigid motion from the pose they were mapped with to the corrected one), so that
// the whole map agrees with the loop. The graph stops growing (and the map stays put) once the map
// has not grown for mapping_idle_s: after the mapping rounds nothing changes.
struct MapCorrectionParams
{
  bool enabled = true;
  double loop_min_age_s = 10.0;  // anchor this much older than the frame: a loop closure
  double mapping_idle_s = 3.0;   // no new cell for this long: mapping over, graph frozen
  // Odometry edge between consecutive frames dt apart: sigma = min + rate * dt.
  double odom_sigma_xy_m_per_s = 0.02;
  double odom_sigma_yaw_rad_per_s = 0.003;
  double odom_min_sigma_xy_m = 0.001;
  double odom_min_sigma_yaw_rad = 0.0005;
  double fix_sigma_scale = 1.0;    // fix covariance multiplied by this squared
  double huber_k = 3.0;            // Huber threshold of fix edges, in sigmas
  double loop_gate_m = 0.5;        // a loop edge this far from the graph's estimate is refused
  double loop_gate_rad = 0.15;     // same, yaw
  double optimize_period_s = 0.5;  // at most one optimization per this much frame time
  int iterations = 5;              // Gauss-Newton iterations per optimization
  int max_nodes = 20000;           // beyond this the graph is frozen
  // Fixes on recent cells as edges too (else the EKF's trajectory, which took them, is the odometry).
  bool tracking_edges = false;
  // Loop edges carry the fix's yaw; off, only its x, y (a yaw from a footprint that overlaps the old
  // cells only in part is poor; the positions along a loop closure constrain the yaw anyway).
  bool loop_yaw = false;
  // An optimization that would move any cell further than this (m) is refused: the graph goes back to
  // the poses its cells are placed with and the loop edges added since the last applied optimization
  // are dropped. With a 10 mrad yaw floor on fresh-cell fixes, the end-of-round loop closures on the
  // gym floor asked to move a lobe's cells by 0.17-0.23 m (the map's own error was 1-2 cm there); the
  // shipped flights' accepted corrections move cells 0.07 m at most, the gtest's 12 m drift loop 0.12 m.
  // 0 = off.
  double max_cell_move_m = 0.15;

  void validate() const;  // throws ardrone_common::ParamError naming the first bad value
};

// Declares the keys (map_correction/...) of config/localizer.yaml bound to p.
void declareParams(ardrone_common::ParamSchema& s, MapCorrectionParams& p);

// What one observe() did.
struct MapCorrectionStep
{
  bool node_added = false;
  bool loop = false;          // the frame's fix was a loop closure (edge added)
  bool loop_refused = false;  // a loop closure refused by the gate
  bool optimized = false;     // the graph was optimized and the map moved
  bool refused = false;       // an optimization would have moved a cell beyond max_cell_move_m: not applied
  std::size_t cells_moved = 0;
  double max_cell_move_m = 0.0;
  double chi2_before = 0.0;  // of the graph, before and after the optimization
  double chi2_after = 0.0;
};

}  // namespace localizer

#endif  // LOCALIZER_MAP_CORRECTION_PARAMS_H
