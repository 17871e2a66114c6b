# AR.Drone 2.0 bottom camera as streamed: the QVGA sensor upscaled into the 640x360 stream.
# Sample calibration published with ardrone_autonomy (AutonomyLab/ardrone_autonomy,
# data/camera_info/ardrone_bottom.yaml), as quoted in docs/PROTOCOL.md §6: fx 700.5,
# fy 701.7, cx 319.5, cy 218.7, k1 0.018, k2 0.052 (p1, p2, k3 not given: 0). Pinhole FOV about
# 49 x 29 deg. One drone's calibration: calibrate your own.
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
