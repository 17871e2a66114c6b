# camera_info_manager / camera_calibration format; the AR.Drone 2 sample bottom calibration at
# 640x360 (ardrone_autonomy data/camera_info/ardrone_bottom.yaml, via docs/PROTOCOL.md §6).
image_width: 640
image_height: 360
camera_name: ardrone_bottom
camera_matrix:
  rows: 3
  cols: 3
  data: [700.5, 0.0, 319.5, 0.0, 701.7, 218.7, 0.0, 0.0, 1.0]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0.018, 0.052, 0.0, 0.0, 0.0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
projection_matrix:
  rows: 3
  cols: 4
  data: [700.5, 0.0, 319.5, 0.0, 0.0, 701.7, 218.7, 0.0, 0.0, 0.0, 1.0, 0.0]
