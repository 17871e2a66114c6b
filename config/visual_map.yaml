# visual_map: the feature_extractor node (section extractor, loaded into its private namespace) and
# the mapper node visual_map (sections mapper, texture, features, elevation). Every key is optional;
# the value shown is the default. Dijkshoorn & Visser (2011), section 3.3.

extractor:
  detector: SIFT                 # SIFT (128 floats, L2), ORB (32 bytes) or AKAZE (61 bytes, Hamming); SURF is not available. Default SIFT.
  max_keypoints: 300             # keypoint budget per frame, the strongest kept (>= 1). Default 300.
  sift_contrast_threshold: 0.04  # SIFT contrastThreshold (> 0; higher = fewer, stronger keypoints). Default 0.04.
  sift_contrast_reference_pixels: 76800  # pixels (>= 0), frame size (w x h) the threshold is for: 320x240. A smaller
                                 # frame of P pixels uses sift_contrast_threshold x sqrt(P / 76800), so the same field
                                 # of view at a lower resolution gives about as many keypoints per frame (176x144:
                                 # 0.023; unscaled, 176x144 frames had a third of 320x240's keypoints); larger frames
                                 # use the threshold as given. 0 = the threshold as given at every size. Default 76800.
  orb_fast_threshold: 20         # ORB FAST threshold, grey levels (1..255). Default 20.
  akaze_threshold: 0.001         # AKAZE detector response threshold (> 0). Default 0.001.
  mask_border_px: 0              # px; keypoints this close to the image border are ignored (>= 0). Default 0.
  mask_file: ""                  # region-of-interest mask image, same size as the frames, non-zero = use; "" = none. Default "".

mapper:
  map_frame: map                 # fixed frame of the maps; poses come from tf map -> the message's frame. Default map.
  mapping: true                  # update the maps from the start (/visual_map/set_mapping turns it on and off). Default true.
  map_dir: ""                    # map directory loaded at start ("" = start empty). Default "".
  save_dir: ""                   # default directory of /visual_map/save and of save_on_exit. Default "".
  save_on_exit: false            # write the maps to save_dir at shutdown. Default false.
  pose_frame: ""                 # "" = pose of each message's sensor frame from tf (the EKF's map -> ... -> sensor);
                                 # a frame name (e.g. the simulator's ground_truth) = that frame's pose times the
                                 # static mount base_frame -> sensor: maps on another pose source. Default "".
  base_frame: base_link          # frame the sensor mounts are given in (used with pose_frame). Default base_link.
  tf_timeout_s: 0.2              # s (0..2) of wall time, how long to wait for the pose at a message's stamp (wall time:
                                 # a paused simulated clock, the simulator's lockstep, must not stall it). Default 0.2.
  publish_period_s: 1.0          # s (> 0), period of the display topics and diagnostics. Default 1.0.
  snapshot_period_s: 5.0         # s (> 0), latched full /visual_map/feature_cells_snapshot at most this often. Default 5.0.
  texture_image_max_px: 2048     # px (64..16384), /visual_map/texture is downscaled to this longest edge. Default 2048.
  texture_cloud_step_m: 0.02     # m (> 0), spacing of the /visual_map/texture_cloud points. Default 0.02.

texture:
  resolution_m_per_px: 0.004883  # m/px (> 0), canvas resolution (eq. 7; the paper's 4.883 mm/px). Default 0.004883.
  tile_size_px: 256              # px (16..4096), edge of a canvas tile; the canvas grows tile by tile. Default 256.
  overlap: overwrite             # overwrite (the paper: newest frame wins), first (keep painted pixels) or feather (weighted mean). Default overwrite.
  max_tilt_rad: 0.35             # rad (0..pi/2), frames tilted further from straight down are skipped (also for the feature map). Default 0.35.
  min_altitude_m: 0.7            # m, camera height above the floor below which frames are skipped (core default 0.15).
                                 # 0.7 here: no map is made during take-off, where cells mapped from a low, fast-changing
                                 # altitude turned the localized yaw by ~0.06 rad and the whole map with it (gym, 3 rounds
                                 # offline, refined: 25 cm RMS at 0.15, 6.7 at 0.5, 3.2 at 0.7, 4.2 at 0.75). Flights
                                 # below it map nothing: lower it for them.
  max_altitude_m: 5.0            # m, camera height above which frames are skipped. Default 5.0.
  min_contrast: 3.0              # grey levels, standard deviation below which a frame is blank (black, empty). Default 3.0.
  min_sharpness: 20.0            # variance of the grey Laplacian below which a frame is blurred and skipped; 0 = off. Default 20.
  floor_z_m: 0.0                 # m, height of the floor plane in map. Default 0.

features:
  cell_size_m: 0.1               # m (> 0), grid cell edge (eq. 9; the paper's 100 mm). Default 0.1.
  policy: keep_first             # keep_first (eq. 10: occupied cells are left alone) or keep_strongest. Default keep_first.
  index_block_cells: 8           # cells (>= 1), edge of a block of the spatial index. Default 8.

elevation:
  resolution_m: 0.05             # m (> 0), OcTree voxel edge. Default 0.05.
  prob_hit: 0.7                  # occupancy probability of the voxel at the echo (0.5..1). Default 0.7.
  prob_miss: 0.4                 # occupancy probability of a voxel the cone passes (0..0.5). Default 0.4.
  clamp_min: 0.12                # probability clamping, lower (0..0.5). Default 0.12.
  clamp_max: 0.97                # probability clamping, upper (0.5..1). Default 0.97.
  cone_rings: 2                  # rings of rays around the beam sampling the Range's field of view (>= 0). Default 2.
  rays_per_ring: 8               # rays per ring (>= 3). Default 8.
