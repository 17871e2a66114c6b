# Parameters of the localizer (frame-to-map matching, Dijkshoorn & Visser 2011, section 3.4), loaded into
# the node's private namespace by launch/include/localizer.launch. Every key is optional; the value written
# here is the default. Unknown keys are reported with a warning; a mistyped key stops the node.
#
# Per frame: the keypoints of /visual_map/frame_features are cast to the floor with the EKF's pose at the
# frame's stamp (eq. 5-6), matched against the feature-map cells inside a window around them (eq. 11-12),
# and the translation between both sets is estimated with RANSAC (eq. 13-17). A fix goes to the EKF on
# /localizer/pose; every frame's outcome goes to /localizer/result.

# ---- Mode ----------------------------------------------------------------------------------------------
# paper: section 3.4 as written (nearest-neighbour matching, T of the best 3-pair sample, fix when c_T >
#   fix_confidence, Kabsch yaw on the inliers when c_T > yaw_confidence, covariance from eq. 15-16).
# refined: ratio test / cross-check, the same RANSAC, then a least-squares rigid refit (x, y, yaw) on all
#   inliers and a covariance from their residuals. Default: refined (more accurate than paper on the
#   benchmark frames and on the simulator runs, see src/localizer/README.md).
mode: refined

# ---- Frame -------------------------------------------------------------------------------------------
# Fewer keypoints on the floor than this: no attempt, status "few features". Default: 8.
min_frame_features: 8
# Frames taken with the estimate's base_link lower than this above the floor (m) are not matched (status
# "below min_altitude_m", not a failure): during take-off the footprint is small and the altitude changes
# fast, and fixes there turned the estimate's yaw by ~0.05 rad, which the map then kept. 0 = off. Default: 0
# (gym, 3 rounds offline, refined: 0.5 took 25 cm RMS to 11.5 cm with mapping from 0.15 m, and changed nothing
# once visual_map.yaml maps from 0.7 m only, which fixes the cause).
min_altitude_m: 0.0

# ---- Search window (square, map frame, centred on the frame's features cast with the estimate) ---------
# Half extent = footprint radius + margin; margin = window_k_sigma * (sigma_xy + radius * sigma_yaw) from
# the EKF covariance, clamped to [window_min_margin_m, window_max_margin_m] (m). When the wanted margin
# exceeds the maximum, the localizer is lost and searches the whole map. Defaults: 3.0, 0.25, 2.0.
window_k_sigma: 3.0
window_min_margin_m: 0.25
window_max_margin_m: 2.0

# ---- Matching (refined mode only; paper mode takes every frame feature's nearest map feature) ----------
# Lowe's ratio: keep a match when best < ratio * second best distance; 0 = off. Default: 0.8.
refined_ratio: 0.8
# Keep a match only when it is mutual (the map feature's nearest frame feature too). Default: false.
refined_cross_check: false

# ---- Translation RANSAC (eq. 13-17) ----------------------------------------------------------------------
# Hypotheses per frame (every subset when there are fewer). 1000 take ~0.1 ms. Default: 4000.
ransac_iterations: 4000
# Pairs per hypothesis, N of eq. 13-16 (the paper: 3). Default: 3.
ransac_sample_size: 3
# theta_d of eq. 17 (m; the paper: 200 mm). Default: 0.2.
theta_d_m: 0.2
# A pair is an inlier of T when |offset - T| is below this (m). Default: 0.05.
inlier_threshold_m: 0.05
# Fewer matches / inliers: no fix. Defaults: 6, 6.
min_matches: 6
min_inliers: 6
# The paper's degenerate case (many frame features matched to one map feature): the inliers must reach
# this many distinct map features, or there is no fix ("degenerate"). Default: 5.
min_distinct_map_features: 5
# c_T of T_best above which a fix is made (both modes). Default: 0.8.
fix_confidence: 0.8
# c_T above which paper mode corrects yaw with Kabsch ("exceptionally high"). Default: 0.95.
yaw_confidence: 0.95
# A tracking fit asking for a larger yaw correction is refused (rad). Default: 0.2.
max_yaw_correction_rad: 0.2

# ---- Refined mode: rigid refit ---------------------------------------------------------------------------
# Inlier threshold of the rigid refit (m), its passes, and the inlier spread below which only the
# translation is applied (m). Defaults: 0.03, 3, 0.1.
refined_inlier_threshold_m: 0.03
refined_iterations: 3
refined_min_spread_m: 0.1
# Loop closure while mapping: when > 0, a frame is first matched against only the window's cells mapped
# at least this long (s of frame time) before it, and a fix from those is taken; otherwise the whole window
# is tried. Fixes against cells a few frames old only confirm the estimate's own drift; cells from an
# earlier pass over the same floor correct it. 0 = off. Default: 10, as map_correction/loop_min_age_s: the
# loop closures then come from old cells alone (alone, without the map correction, it changed little:
# gym, 3 rounds offline, refined: 5 s gave 6.2 / 6.6 / 6.7 cm instead of 6.7 / 7.1 / 7.1 with mapping from
# 0.5 m, 3.3 / 3.2 / 3.2 instead of 3.2 with mapping from 0.7 m; 10 and 20 s the same as 5).
refined_min_cell_age_s: 10.0
# Floor of the yaw sigma of a refined fix on cells younger than refined_min_cell_age_s (the fallback when the
# old cells alone gave none: tracking against the map being built; rad). Those cells carry the estimate's own
# yaw of a few frames before, so their yaw is visual odometry's; with the 0.005 floor on every frame the yaw
# walks while mapping (concrete: -10 to -24 mrad on the right lobe, which the map keeps). 0 = such fixes give
# x, y only (the gyro alone then drifts +36 mrad in 20 s on concrete: 10 cm RMS). Default: 0.005, as
# min_sigma_yaw_rad (11 rounds offline, 320x240, refined: 0.01 takes concrete from 4.6 to 3.8 cm but gym
# from 2.8 to 4.0 cm; localizer README, "The paper's section 4.3 experiment").
refined_fresh_sigma_yaw_rad: 0.005

# ---- Covariance of a fix ---------------------------------------------------------------------------------
# Floors of the published standard deviations (the fit does not see the map's own error), in m and rad,
# and paper mode's yaw sigma when it corrects yaw (rad). A component not measured gets variance 1e6 (the
# EKF ignores variances at or above its unused_variance). Defaults: 0.01, 0.005, 0.02.
min_sigma_xy_m: 0.01
min_sigma_yaw_rad: 0.005
paper_sigma_yaw_rad: 0.02

# ---- Lost and relocalization ------------------------------------------------------------------------------
# Lost after this many frames in a row without a fix (bad input does not count). Default: 15.
lost_after_failures: 15
# While lost, match against the whole map (FLANN kd-trees for float, LSH for binary descriptors) with a
# rigid two-point RANSAC that allows any yaw. The fixes go to the EKF, which re-anchors through its pose
# recovery; found again once a fix agrees with the estimate's own window. Default: true.
relocalization: true
# Ratio test of the whole-map search. Default: 0.8.
reloc_ratio: 0.8
# FLANN leaves (kd-tree) or probes (LSH) visited per query. Default: 64.
reloc_checks: 64
# Two-point hypotheses of the rigid RANSAC. Default: 1000.
reloc_iterations: 1000
# Its inlier threshold (m) and the inliers a relocalized fix needs. Defaults: 0.04, 12.
reloc_inlier_threshold_m: 0.04
reloc_min_inliers: 12
# While the map keeps changing, rebuild the whole-map index at most this often (s). Default: 2.0.
reloc_index_min_age_s: 2.0

# ---- Map correction after loop closures (refined only; localizer README, "Map correction") ----------------
# While the map is being built, every frame is a node of a 2-D pose graph: odometry edges between
# consecutive frames (the EKF's motion), an edge per fix to the frame that mapped most of its inlier
# cells. A fix on cells mapped loop_min_age_s or more before the frame closes a loop: the graph is
# optimized and every frame's cells in the localizer's map are re-cast with its corrected pose.
map_correction:
  # Default: true.
  enabled: true
  # A fix on cells this much older than the frame is a loop closure (s). Default: 10.0.
  loop_min_age_s: 10.0
  # The map has not grown for this long: mapping is over, the graph and the map stay put (s). Default: 3.0.
  mapping_idle_s: 3.0
  # Odometry edge sigma between frames dt apart: min + rate * dt (m, m/s; rad, rad/s).
  # Defaults: 0.001, 0.02, 0.0005, 0.003.
  odom_min_sigma_xy_m: 0.001
  odom_sigma_xy_m_per_s: 0.02
  odom_min_sigma_yaw_rad: 0.0005
  odom_sigma_yaw_rad_per_s: 0.003
  # The fixes' covariance enters the graph with its sigmas multiplied by this. Default: 1.0.
  fix_sigma_scale: 1.0
  # Huber threshold of the fix edges (sigmas). Default: 3.0.
  huber_k: 3.0
  # A loop closure this far from the graph's own estimate is refused (m, rad). Defaults: 0.5, 0.15.
  loop_gate_m: 0.5
  loop_gate_rad: 0.15
  # At most one optimization per this much frame time during a loop closure (s). Default: 0.5.
  optimize_period_s: 0.5
  # Gauss-Newton iterations per optimization. Default: 5.
  iterations: 5
  # The graph stops growing beyond this many frames. Default: 20000.
  max_nodes: 20000
  # Fixes on recent cells (tracking) as edges of the graph too; off, the EKF's trajectory, which took
  # them, is the odometry. Default: false.
  tracking_edges: false
  # Loop edges carry the fix's yaw; false: x, y only (the positions along a loop closure constrain the
  # yaw). Default: false.
  loop_yaw: false
  # An optimization that would move any cell further than this is refused (m): the graph goes back to the
  # poses the cells are placed with and drops the loop edges added since the last applied optimization. The
  # accepted corrections of the shipped flights move cells 0.07 m at most (a 12 m loop drifting 2 mrad/s in
  # the gtest: 0.12 m); with refined_fresh_sigma_yaw_rad 0.01 an end-of-round loop closure on the gym floor
  # asked for 0.17-0.23 m and bent a lobe 10-16 cm away from the truth; with the defaults, a 3-round gym flight's
  # end-of-round closure asked for 0.43 m (round 2: 17.0 cm RMS; refused: 4.7 cm). 0 = off. Default: 0.15.
  max_cell_move_m: 0.15

# ---- Node ----------------------------------------------------------------------------------------------------
# Frame of the fixes and of the feature cells, and the drone's body frame. Defaults: map, base_link.
map_frame: map
base_frame: base_link
# Wait this long (wall time: a paused simulated clock, the simulator's lockstep, must not stall it) for the
# EKF's tf map -> base_link at a frame's stamp (s). Default: 0.1.
tf_timeout_s: 0.1
# The EKF's odometry, for the covariance that sizes the window. Default: /ardrone_ekf/odometry.
odometry_topic: /ardrone_ekf/odometry
# An odometry covariance further than this from the frame's stamp is not used (s). Default: 0.5.
covariance_max_age_s: 0.5
# Standard deviations assumed without a usable odometry covariance (m, rad). Defaults: 0.3, 0.05.
default_sigma_xy_m: 0.3
default_sigma_yaw_rad: 0.05
# Publish /localizer/debug_image (keypoints, inliers green, outliers red) on the frame from image_topic
# (grey when the image is not at hand); drawn only while someone subscribes. Defaults: true,
# /ardrone/bottom/image_raw.
debug_image: true
image_topic: /ardrone/bottom/image_raw
# Height of the match lines in rviz (m). Default: 0.01.
marker_z_m: 0.01
# Diagnostics warn when no frame or no fix came for this long (s). Default: 2.0.
stale_after_s: 2.0
# A frame whose result is published more than this after the frame's stamp (simulated or wall time, as
# the node runs) counts as late (frames_late in diagnostics and run_summary.json): the EKF keeps
# history_length_s of history (config/ekf.yaml), so it cannot fuse it. Default: 2.0.
late_after_s: 2.0
